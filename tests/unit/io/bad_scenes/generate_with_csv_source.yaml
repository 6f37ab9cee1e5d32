# expect: particles.source
name: UCM generation needs generated particles
particles: {source: csv, file: ../data_yaml/packing.csv}
stages:
  - {name: gen, kind: generate}
