# expect: stages.0.stress_tolerance
name: stress tolerance outside (0, 0.5)
particles: {source: generate, count: 100}
walls: {x_min: 0.0, x_max: 0.1, y_min: 0.0, y_max: 0.2}
stages:
  - {name: iso, kind: consolidate, stress: 1.0e6, stress_tolerance: 0.5}
