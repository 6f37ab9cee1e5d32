# Dry drained monotonic biaxial compression of a dense sand specimen at sigma'_3 = 1 MPa:
# 1 %/min physical rate, simulated 1000x faster (inertial number ~5e-5), until 8 % axial strain.
# Writes /summary q_f, which a cyclic scene can read with amplitude: fraction_of_qf, q_f_from.
name: monotonic_dry
seed: 21
particles:
  source: generate
  count: 1000
  diameter: {min: 6.0e-3, max: 9.0e-3}
effects: [contacts, rolling_resistance, viscous_damping]
stages:
  - {name: generate, kind: generate, friction: 0.1, local_damping: 0.7, max_steps: 20000000}
  - {name: consolidate, kind: consolidate, stress: 1.0e6, local_damping: 0.7, max_steps: 2000000}
  - name: shear
    kind: monotonic
    strain_rate: 1.6667e-4
    time_scale: 1000
    stress: 1.0e6
    end: {axial_strain: 0.08}
    max_steps: 20000000
outputs: {series_every: 200}
