# expect: particles.count
name: count is not applicable to csv
particles: {source: csv, file: ../data_yaml/packing.csv, count: 3}
walls: {x_min: 0.0, x_max: 0.1, y_min: 0.0, y_max: 0.2}
stages:
  - {name: settle, kind: relax, end: {unbalanced_force_ratio: 1.0e-3}}
