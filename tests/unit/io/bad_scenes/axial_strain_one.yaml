# expect: stages.0.end.axial_strain
name: axial strain outside (0, 1)
particles: {source: generate, count: 100}
walls: {x_min: 0.0, x_max: 0.1, y_min: 0.0, y_max: 0.2}
stages:
  - {name: shear, kind: monotonic, strain_rate: 1.0e-4, end: {axial_strain: 1.0}}
