# expect: walls
name: walls given although UCM sizes the box
particles: {source: generate, count: 100}
walls: {x_min: 0.0, x_max: 0.1, y_min: 0.0, y_max: 0.2}
stages:
  - {name: gen, kind: generate}
