# expect: stages.0.ucm.layers
name: UCM with a fractional layer count
particles: {source: generate, count: 100}
stages:
  - {name: gen, kind: generate, ucm: {layers: 4.5}}
