# expect: particles.count
name: too many disks for the box
particles:
  source: generate
  count: 500
  diameter: {min: 6.0e-3, max: 9.0e-3}
  packing_fraction: 0.5
walls: {x_min: 0.0, x_max: 0.1, y_min: 0.0, y_max: 0.2}
stages:
  - {name: settle, kind: relax, end: {unbalanced_force_ratio: 1.0e-3}}
