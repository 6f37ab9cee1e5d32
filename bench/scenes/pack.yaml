# Builds the dense unbonded packing the benchmarks run on: N disks, d uniform 6-9 mm, compressed
# frictionless to porosity 0.16 (just past jamming: about 4 contacts per disk), then relaxed. scripts/bench sets particles.count and walls.
name: bench_pack
seed: 11
particles:
  source: generate
  count: 6000
  diameter: {min: 6.0e-3, max: 9.0e-3}
walls: {x_min: 0.0, x_max: 0.52, y_min: 0.0, y_max: 1.04}
effects: [contacts, rolling_resistance, viscous_damping]
stages:
  - name: compress
    kind: move_walls
    wall_velocity: {left: 1.0, right: -1.0, bottom: 2.0, top: -2.0}
    local_damping: 0.7
    friction: 0.0
    end: {porosity: 0.16}
    max_steps: 5000000
  - name: relax
    kind: relax
    local_damping: 0.7
    friction: 0.0
    end: {unbalanced_force_ratio: 1.0e-2, duration: 0.03}
    max_steps: 5000000
outputs: {series_every: 1000, snapshot_at_start: false, snapshot_at_stage_end: true}
