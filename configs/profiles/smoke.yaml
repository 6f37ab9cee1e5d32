# Smoke profile: every target of the study on a small specimen, in CI (< 15 min on 2 cores).
# Same conditions and calibration as the paper profile; smaller sample, fewer cycles.
name: smoke
description: 300-disk specimen, 3 MHBS cycles; every figure and table in minutes (CI)
particles: 300
seed: 21
time_scale: {monotonic: 1000, cyclic: 1000}
cycles: {mhbs: 3, sand: 30}
monotonic_max_strain: 0.08
series_every: {preparation: 1000, monotonic: 200, cyclic: 50}
max_steps: {preparation: 20000000, shear: 100000000}
cycles_used_from: 2            # E_d, lambda_d = mean over cycles >= this (all if fewer)
threads: 1                     # OpenMP threads per run (snakemake runs --cores of them at once)
render_width: 1600
validation: {settling_reynolds: [0.1, 10, 500], terzaghi_seed: 7}
resources: {mem_mb: 1000, runtime_min: 30}
