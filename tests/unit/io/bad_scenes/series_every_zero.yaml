# expect: outputs.series_every
name: series every zero steps
particles: {source: generate, count: 10}
walls: {x_min: 0.0, x_max: 0.1, y_min: 0.0, y_max: 0.2}
stages:
  - {name: settle, kind: relax, end: {unbalanced_force_ratio: 1.0e-3}}
outputs: {series_every: 0}
