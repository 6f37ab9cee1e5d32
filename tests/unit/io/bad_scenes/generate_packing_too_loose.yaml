# expect: particles.packing_fraction
name: the disks do not fit the provisional UCM box at this packing fraction
particles: {source: generate, count: 100, packing_fraction: 0.3}
stages:
  - {name: gen, kind: generate, ucm: {void_ratio: 0.25}}
