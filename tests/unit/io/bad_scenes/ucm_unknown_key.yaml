# expect: stages.0.ucm.layer
name: UCM key misspelt
particles: {source: generate, count: 100}
stages:
  - {name: gen, kind: generate, ucm: {layer: 5}}
