# Parameters shared by every run of the study (paper Table 1 and docs/calibration.md). The
# workflow (workflow/scripts/make_scene.py) builds each run's scene from this file, the series
# files (T01, T02, T03, sand) and the profile (configs/profiles/). Keys under `materials`,
# `damping`, `fluid`, `mh` are scene keys (docs/configs.md) copied into every scene verbatim.
materials:
  particle: {density: 2650, kn: 6.0e8, ks: 4.0e8, kn_over_kun: 0.95, friction: 0.5, rolling_beta: 0.5}
  wall: {kn: 6.0e8, ks: 4.0e8, friction: 0.0}
damping: {restitution: 0.5, calibration: exact}
fluid: {mode: lumped, pressure: 1.0e7}          # p0 = 10 MPa back pressure, lumped undrained solver
mh:                                              # the study's calibration (docs/calibration.md)
  density: 900
  strength: {form: linear, linear: {q_ref: 1.5e7, k_sigma: 0.42, k_t: -0.15e6, k_rho: 20.0e6}}
  rate: {a: -3.7, b: -1.0, t_star: 273, sign_fix: true, min_rate: 1.0, min_strength_fraction: 0.05}
bonding: {min_thickness_floor: 5.0e-4, threshold_saturation: 0.0, max_gap: 0.0}
specimen:
  diameter: {min: 6.0e-3, max: 9.0e-3}
  ucm: {layers: 5, undercompaction: 0.15, exponent: 2.0, void_ratio: 0.25, aspect_ratio: 2.0}
  generation_friction: 0.1
  preparation_damping: 0.7                      # local damping of generation and consolidation
  activation_stress: 2.0e5                       # sigma' at which bonds are activated [Pa]
loading:
  strain_rate: 1.6667e-4                         # 1 %/min [1/s]
  q_cyc_fraction: 0.8333333333333334             # q_cyc = 5/6 q_f (physics.md §7.3)
  monotonic_drainage: drained                    # q_f from drained monotonic tests (§7.1)
  liquefaction_strain: 0.05
  liquefaction_p_ratio: 0.05
grid: {x: 15, y: 30}                             # CFD cells of the paper (Fig. 8)
