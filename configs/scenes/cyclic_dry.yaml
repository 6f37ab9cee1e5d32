# Dry cyclic biaxial test: the dense specimen at sigma'_3 = 1 MPa, axial loading at 1 %/min
# (x 1000) reversed at q = +-0.5 MPa, 3 cycles. /cycles holds E_d and lambda_d per cycle.
# For q_cyc = 5/6 q_f of a monotonic run: amplitude: fraction_of_qf, q_f_from: <result.h5>.
name: cyclic_dry
seed: 21
particles:
  source: generate
  count: 1000
  diameter: {min: 6.0e-3, max: 9.0e-3}
effects: [contacts, rolling_resistance, viscous_damping]
stages:
  - {name: generate, kind: generate, friction: 0.1, local_damping: 0.7, max_steps: 20000000}
  - {name: consolidate, kind: consolidate, stress: 1.0e6, local_damping: 0.7, max_steps: 2000000}
  - name: cyclic
    kind: cyclic
    strain_rate: 1.6667e-4
    time_scale: 1000
    stress: 1.0e6
    amplitude: value
    q_cyc: 5.0e5
    end: {cycles: 3}
    max_steps: 20000000
outputs: {series_every: 100}
