# Particles from a CSV file given relative to this file's folder.
name: from csv
particles: {source: csv, file: packing.csv}
walls: {x_min: 0.0, x_max: 0.1, y_min: 0.0, y_max: 0.1}
stages:
  - {name: settle, kind: relax, end: {unbalanced_force_ratio: 1.0e-4}}
