# Benchmark scene: a dense packing (particles.file and walls set by scripts/bench) under slow
# biaxial compression, unbonded law with rolling resistance and dashpots, friction 0.5.
name: dense
particles:
  source: csv
  file: placeholder.csv
walls: {x_min: 0.0, x_max: 1.0, y_min: 0.0, y_max: 1.0}
effects: [contacts, rolling_resistance, viscous_damping]
stages:
  - name: shear
    kind: move_walls
    wall_velocity: {left: 0.0, right: 0.0, bottom: 0.01, top: -0.01}
    end: {duration: 1.0}
    max_steps: 100000000
