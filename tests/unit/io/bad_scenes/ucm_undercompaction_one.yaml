# expect: stages.0.ucm.undercompaction
name: UCM undercompaction outside [0, 1)
particles: {source: generate, count: 100}
stages:
  - {name: gen, kind: generate, ucm: {undercompaction: 1.0}}
