# expect: stages.0.q_f_from
name: q_f_from names a result that does not exist
particles: {source: generate, count: 100}
walls: {x_min: 0.0, x_max: 0.1, y_min: 0.0, y_max: 0.2}
stages:
  - {name: cyc, kind: cyclic, strain_rate: 1.0e-4, q_f_from: no_such_monotonic.h5}
