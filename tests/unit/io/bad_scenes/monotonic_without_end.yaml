# expect: stages.1.end
name: monotonic stage without an end criterion
particles: {source: generate, count: 100}
walls: {x_min: 0.0, x_max: 0.1, y_min: 0.0, y_max: 0.2}
stages:
  - {name: iso, kind: consolidate, stress: 1.0e6}
  - {name: shear, kind: monotonic, strain_rate: 1.0e-4}
