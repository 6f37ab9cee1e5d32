# expect: walls
name: a list where a mapping is expected
particles: {source: generate, count: 100}
walls: [0.0, 0.1, 0.0, 0.2]
stages:
  - {name: settle, kind: relax, end: {unbalanced_force_ratio: 1.0e-3}}
