# expect: stages.0.stress
name: consolidate stage without a target stress
particles: {source: generate, count: 100}
walls: {x_min: 0.0, x_max: 0.1, y_min: 0.0, y_max: 0.2}
stages:
  - {name: iso, kind: consolidate, end: {unbalanced_force_ratio: 1.0e-4}}
