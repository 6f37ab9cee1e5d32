# expect: stages.1.bonding.max_gap
name: a bond gap the neighbour skin cannot hold (max_gap >= skin / 2)
particles: {source: generate, count: 40, diameter: {min: 6.0e-3, max: 9.0e-3}}
walls: {x_min: 0.0, x_max: 0.1, y_min: 0.0, y_max: 0.1}
effects: [contacts, bonds]
neighbour: {skin: 1.6e-3}
stages:
  - {name: settle, kind: relax, end: {duration: 1.0e-5}}
  - {name: activate, kind: activate_bonds, bonding: {saturation: 0.25, max_gap: 1.0e-3}}
