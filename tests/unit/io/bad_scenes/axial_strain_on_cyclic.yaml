# expect: stages.0.end.axial_strain
name: end.axial_strain on a cyclic stage
particles: {source: generate, count: 100}
walls: {x_min: 0.0, x_max: 0.1, y_min: 0.0, y_max: 0.2}
stages:
  - {name: cyc, kind: cyclic, strain_rate: 1.0e-4, q_f: 2.0e6, end: {axial_strain: 0.1}}
