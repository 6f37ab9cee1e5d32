# Paper profile: the study's 6000-disk specimen and conditions (physics.md §5.1, §7.3-7.4).
name: paper
description: the study's 6000-disk specimen, 10 MHBS cycles, sand up to 30 cycles
particles: 6000
seed: 21
time_scale: {monotonic: 1000, cyclic: 1000}
cycles: {mhbs: 10, sand: 30}
monotonic_max_strain: 0.08
series_every: {preparation: 2000, monotonic: 500, cyclic: 200}
max_steps: {preparation: 200000000, shear: 2000000000}
cycles_used_from: 2
threads: 1
render_width: 1600
validation: {settling_reynolds: [0.1, 10, 500], terzaghi_seed: 7}
resources: {mem_mb: 4000, runtime_min: 600}
