# Paper profile: the study's 6000-disk specimen and conditions (physics.md §5.1, §7.3-7.4).
name: paper
description: the study's 6000-disk specimen, 10 MHBS cycles, sand up to 30 cycles
particles: 6000
seed: 21
time_scale: {monotonic: 1000, cyclic: 1000}
# time_step.safety of every run: the step as a fraction of sqrt(m/sum k) (physics.md §11). 0.4
# costs half of 0.2; at 6000 disks it moves E_d by 0.02 % and the peak excess pore pressure by
# 0.01 % from 0.2, but lambda_d by -3.3 % (first order in the step; docs/accuracy.md, "The
# safety knob"); 0.8 does not settle. Set 0.2 here and in accuracy.base for the smaller bias.
safety: 0.4
cycles: {mhbs: 10, sand: 30}
monotonic_max_strain: 0.08
series_every: {preparation: 2000, monotonic: 500, cyclic: 200}
max_steps: {preparation: 200000000, shear: 2000000000}
cycles_used_from: 2
threads: 1
# The specimen's: every run waits for it, so it has the machine to itself (the two validation
# jobs, ~30 s, run after it). On 2 threads it takes 291 s instead of 377 s, the same result; its
# UCM stacks of fewer than 3000 disks stay on one thread (mhdem --min-disks-per-thread;
# docs/performance.md, round 9).
specimen_threads: 2
# Runs started as soon as their inputs exist (scripts/reproduce passes them to snakemake
# --prioritize): the longest one (47 min on one core at safety 0.2, docs/reproduction.md) would otherwise be
# picked among the ready jobs at random and could start last, leaving one core idle at the end.
prioritize: [mhbs/cyc_T283_S25_s0.1_qmhbs.h5]
render_width: 1600
validation: {settling_reynolds: [0.1, 10, 500], terzaghi_seed: 7}
resources: {mem_mb: 4000, runtime_min: 600}
# The accuracy_cost sweep (issue 9, docs/accuracy.md) around this profile's settings. Each knob's
# list runs from its most accurate value to its least accurate one; the reference takes the
# first value of every list.
accuracy:
  cycles: 5
  # The issue's base case is q_cyc,MHBS = 5/6 q_f,MHBS (physics.md §7.3), but with this
  # calibration the 6000-disk sample fails in cycle 1 there (4054 of 8427 bonds broken, no cycle
  # to measure E_d or lambda_d on; docs/accuracy.md, docs/reproduction.md). 0.4 keeps it elastic;
  # set 0.8333333333333334 to run the sweep as specified once the calibration does.
  q_cyc_fraction: 0.4
  # the chaos floor: the base with its time step longer by each of these; its scatter is the
  # range of the base and these runs (docs/accuracy.md, "Chaos floor")
  floor_perturbations: [1.0e-3, 2.0e-3, 3.0e-3, 4.0e-3]
  # The reference (every knob at its accurate end) is the sweep's longest job by far, its
  # critical path: on 2 threads it runs 1.6-1.75x faster than on one (~2.9 h instead of ~4.8 h;
  # docs/accuracy.md), and the rest of the sweep fits before or after it.
  reference_threads: 2
  base: {time_scale: 1000, safety: 0.4, particles: 6000, fluid: lumped, coupling: 1}
  knobs:
    time_scale: [100, 316.228, 1000, 3162.28, 10000]
    safety: [0.1, 0.2, 0.4]
    particles: [12000, 6000, 3000, 1500]
    fluid: [grid30x60, grid15x30, lumped]
    coupling: [1, 10, 100]
