# Benchmark scene: the dense packing of dense.yaml (particles.file and walls set by scripts/bench)
# bonded at S_MH = 25 % with the lumped undrained pore fluid (the study's calibration, as
# configs/scenes/undrained_cyclic_mhbs.yaml), then the same slow biaxial compression. `mhdem
# bench` runs the activate_bonds stage untimed and times the shear stage.
name: bonded
particles:
  source: csv
  file: placeholder.csv
walls: {x_min: 0.0, x_max: 1.0, y_min: 0.0, y_max: 1.0}
effects: [contacts, rolling_resistance, viscous_damping, bonds, pore_fluid]
mh:
  temperature: 283.0
  strength: {form: linear, linear: {q_ref: 1.5e7}}
  rate: {sign_fix: true, min_rate: 1.0}
fluid:
  mode: lumped
  pressure: 1.0e7
stages:
  - {name: activate, kind: activate_bonds, bonding: {saturation: 0.25, min_thickness_floor: 5.0e-4}}
  - name: shear
    kind: move_walls
    drainage: undrained
    wall_velocity: {left: 0.0, right: 0.0, bottom: 0.01, top: -0.01}
    end: {duration: 1.0}
    max_steps: 100000000
