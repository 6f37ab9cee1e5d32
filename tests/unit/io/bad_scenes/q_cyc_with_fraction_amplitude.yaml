# expect: stages.0.q_cyc
name: q_cyc does not apply to amplitude fraction_of_qf
particles: {source: generate, count: 100}
walls: {x_min: 0.0, x_max: 0.1, y_min: 0.0, y_max: 0.2}
stages:
  - {name: cyc, kind: cyclic, strain_rate: 1.0e-4, q_f: 2.0e6, q_cyc: 5.0e5}
