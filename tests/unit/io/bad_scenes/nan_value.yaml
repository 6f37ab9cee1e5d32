# expect: walls.x_max
name: NaN wall position
particles: {source: generate, count: 100}
walls: {x_min: 0.0, x_max: .nan, y_min: 0.0, y_max: 0.2}
stages:
  - {name: settle, kind: relax, end: {unbalanced_force_ratio: 1.0e-3}}
