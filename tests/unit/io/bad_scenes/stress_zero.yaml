# expect: stages.0.stress
name: a zero consolidation stress
particles: {source: generate, count: 100}
walls: {x_min: 0.0, x_max: 0.1, y_min: 0.0, y_max: 0.2}
stages:
  - {name: iso, kind: consolidate, stress: 0}
