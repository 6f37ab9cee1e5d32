# expect: stages.0.ucm.aspect_ratio
name: UCM specimen of no height
particles: {source: generate, count: 100}
stages:
  - {name: gen, kind: generate, ucm: {aspect_ratio: 0}}
