# expect: stages.1.kind
name: two generate stages
particles: {source: generate, count: 100}
stages:
  - {name: gen, kind: generate}
  - {name: gen2, kind: generate}
