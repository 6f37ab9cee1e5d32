# expect: stages.0.time_scale
name: a time scale below 1
particles: {source: generate, count: 100}
walls: {x_min: 0.0, x_max: 0.1, y_min: 0.0, y_max: 0.2}
stages:
  - {name: shear, kind: monotonic, strain_rate: 1.0e-4, time_scale: 0.5, end: {axial_strain: 0.1}}
