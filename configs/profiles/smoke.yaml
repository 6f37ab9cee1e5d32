# Smoke profile: every target of the study on a small specimen, in CI (< 15 min on 2 cores).
# Same conditions and calibration as the paper profile; smaller sample, fewer cycles.
name: smoke
description: 300-disk specimen, 3 MHBS cycles; every figure and table in minutes (CI)
particles: 300
seed: 21
time_scale: {monotonic: 1000, cyclic: 1000}
safety: 0.4                    # time_step.safety of every run (paper.yaml, docs/accuracy.md)
cycles: {mhbs: 3, sand: 30}
monotonic_max_strain: 0.08
series_every: {preparation: 1000, monotonic: 200, cyclic: 50}
max_steps: {preparation: 20000000, shear: 100000000}
cycles_used_from: 2            # E_d, lambda_d = mean over cycles >= this (all if fewer)
threads: 1                     # OpenMP threads per run (snakemake runs --cores of them at once)
specimen_threads: 1            # the specimen's (paper.yaml); 300 disks are too few for two
prioritize: []                 # runs to start first (paper.yaml); none: no run dominates here
render_width: 1600
validation: {settling_reynolds: [0.1, 10, 500], terzaghi_seed: 7}
resources: {mem_mb: 1000, runtime_min: 30}
# The accuracy_cost sweep (docs/accuracy.md), small: two values per knob around the profile's
# settings, three for the cheap ones (time_scale, coupling), whose trend the CI test checks. Each knob's list runs from its most accurate value to its least accurate one; the
# reference takes the first value of every list.
accuracy:
  cycles: 2
  q_cyc_fraction: 0.4          # of q_f,MHBS (docs/accuracy.md: at 5/6 the 300-disk sample fails in cycle 1,
                               # at 0.5 it sits on a bond-breakage tipping point)
  # the chaos floor: the base with its time step longer by each of these; its scatter is the
  # range of the base and these runs (docs/accuracy.md, "Chaos floor")
  floor_perturbations: [1.0e-3, 2.0e-3, 3.0e-3, 4.0e-3, 5.0e-3, 6.0e-3, 7.0e-3, 8.0e-3]
  reference_threads: 1           # 600 disks: a second thread would only idle the other core
  base: {time_scale: 1000, safety: 0.4, particles: 300, fluid: lumped, coupling: 1}
  knobs:
    time_scale: [300, 1000, 3000]
    safety: [0.1, 0.2, 0.4]
    particles: [600, 300]
    fluid: [grid5x10, lumped]
    coupling: [1, 10, 100]
