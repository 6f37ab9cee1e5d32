# expect: stages.0.stress_ratio
name: cyclic amplitude stress_ratio without a ratio
particles: {source: generate, count: 100}
walls: {x_min: 0.0, x_max: 0.1, y_min: 0.0, y_max: 0.2}
stages:
  - {name: cyc, kind: cyclic, strain_rate: 1.0e-4, amplitude: stress_ratio}
