# expect: stages.0.strain_rate
name: monotonic stage without a strain rate
particles: {source: generate, count: 100}
walls: {x_min: 0.0, x_max: 0.1, y_min: 0.0, y_max: 0.2}
stages:
  - {name: shear, kind: monotonic, end: {axial_strain: 0.1}}
