# expect: particles.count
name: more than ten million disks
particles: {source: generate, count: 20000000}
walls: {x_min: 0.0, x_max: 100.0, y_min: 0.0, y_max: 100.0}
stages:
  - {name: settle, kind: relax, end: {unbalanced_force_ratio: 1.0e-3}}
