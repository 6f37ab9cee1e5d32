# Stage templates; values in ALL_CAPS are filled by make_scene.py.
generate: {name: generate, kind: generate, ucm: UCM, friction: GENERATION_FRICTION, local_damping: DAMPING, max_steps: MAX_PREP}
consolidate: {name: NAME, kind: consolidate, stress: STRESS, local_damping: DAMPING, max_steps: MAX_PREP}
activate: {name: activate, kind: activate_bonds, bonding: BONDING}
monotonic:
  name: monotonic
  kind: monotonic
  drainage: DRAINAGE
  strain_rate: STRAIN_RATE
  time_scale: TIME_SCALE
  stress: STRESS
  end: {axial_strain: MAX_STRAIN, past_peak: true}
  max_steps: MAX_SHEAR
cyclic:
  name: cyclic
  kind: cyclic
  drainage: undrained
  strain_rate: STRAIN_RATE
  time_scale: TIME_SCALE
  stress: STRESS
  amplitude: fraction_of_qf
  q_cyc_fraction: Q_CYC_FRACTION
  q_f_from: Q_F_FROM
  liquefaction_strain: LIQ_STRAIN
  liquefaction_p_ratio: LIQ_P_RATIO
  end: {cycles: CYCLES, liquefaction: true}
  max_steps: MAX_SHEAR
