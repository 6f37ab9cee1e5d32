# expect: stages.0.stress_tolerance
name: stress_tolerance on a hold stage
particles: {source: generate, count: 100}
walls: {x_min: 0.0, x_max: 0.1, y_min: 0.0, y_max: 0.2}
stages:
  - {name: rest, kind: hold, stress: 1.0e6, stress_tolerance: 0.01, end: {duration: 0.01}}
