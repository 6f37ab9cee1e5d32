# expect: particles.file
name: csv file that does not exist
particles: {source: csv, file: no_such_packing.csv}
walls: {x_min: 0.0, x_max: 0.1, y_min: 0.0, y_max: 0.2}
stages:
  - {name: settle, kind: relax, end: {unbalanced_force_ratio: 1.0e-3}}
