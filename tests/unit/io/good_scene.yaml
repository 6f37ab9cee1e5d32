# A scene that uses every key with a value different from its default (test_scene_yaml.cpp).
name: good demo
seed: 42
thickness: 0.01
materials:
  particle: {density: 2500, kn: 5.0e8, ks: 3.5e8, kn_over_kun: 0.9, friction: 0.4, rolling_beta: 0.3}
  wall: {kn: 7.0e8, ks: 2.0e8, friction: 0.1}
damping: {restitution: 0.6, calibration: paper_eq25}
particles:
  source: generate
  count: 500
  diameter: {min: 5.0e-3, max: 8.0e-3}
  packing_fraction: 0.45
walls: {x_min: -0.1, x_max: 0.1, y_min: 0.0, y_max: 0.4}
effects: [contacts, rolling_resistance, viscous_damping]
time_step: {mode: fixed, safety: 0.3, value: 1.0e-6}
neighbour: {skin: 1.5e-3}
stages:
  - name: compress
    kind: move_walls
    wall_velocity: {left: 0.5, right: -0.5, bottom: 0.25, top: -0.25}
    local_damping: 0.7
    friction: 0.1
    end: {duration: 0.01, porosity: 0.2, min_duration: 0.001}
    max_steps: 200000
  - name: settle
    kind: relax
    local_damping: 0.0
    end:
      unbalanced_force_ratio: 1.0e-3
      duration: 0.5
    max_steps: 300000
outputs: {series_every: 50, snapshot_every: 1000, snapshot_at_stage_end: false, snapshot_at_start: false}
