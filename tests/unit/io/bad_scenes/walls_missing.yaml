# expect: walls
name: no walls and the first stage is not generate
particles: {source: generate, count: 100}
stages:
  - {name: settle, kind: relax, end: {unbalanced_force_ratio: 1.0e-3}}
