# Continues from the last snapshot of the demo result (a particle source of kind snapshot):
# the disks are loaded, the walls reopened to the demo's initial box, and the packing relaxes.
name: reload_snapshot
particles: {source: snapshot, file: demo_compress.h5, snapshot: -1}
walls: {x_min: 0.0, x_max: 0.24, y_min: 0.0, y_max: 0.48}
effects: [contacts, rolling_resistance, viscous_damping]
stages:
  - {name: hold, kind: relax, end: {duration: 1.0e-4}}
