# expect: stages.0.ucm.layers
name: UCM with no layers
particles: {source: generate, count: 100}
stages:
  - {name: gen, kind: generate, ucm: {layers: 0}}
