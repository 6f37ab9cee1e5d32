# expect: stages.0.q_f
name: cyclic amplitude fraction_of_qf (the default) without q_f or q_f_from
particles: {source: generate, count: 100}
walls: {x_min: 0.0, x_max: 0.1, y_min: 0.0, y_max: 0.2}
stages:
  - {name: cyc, kind: cyclic, strain_rate: 1.0e-4, q_cyc_fraction: 0.8}
