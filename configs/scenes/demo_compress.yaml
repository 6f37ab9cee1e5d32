# Demo: 1000 disks of the paper's sand (d uniform 6-9 mm), placed at random, compressed by the
# four walls to a dense packing, then relaxed to equilibrium. About 10 s on one core.
name: demo_compress
seed: 7
materials:
  particle: {density: 2650, kn: 6.0e8, ks: 4.0e8, kn_over_kun: 0.95, friction: 0.5, rolling_beta: 0.5}
  wall: {kn: 6.0e8, ks: 4.0e8, friction: 0.0}
damping: {restitution: 0.5}
particles:
  source: generate
  count: 1000
  diameter: {min: 6.0e-3, max: 9.0e-3}
walls: {x_min: 0.0, x_max: 0.24, y_min: 0.0, y_max: 0.48}
effects: [contacts, rolling_resistance, viscous_damping]
stages:
  - name: compress
    kind: move_walls
    wall_velocity: {left: 0.25, right: -0.25, bottom: 0.5, top: -0.5}
    local_damping: 0.7
    friction: 0.1          # low friction while packing, for a dense specimen (physics.md §5.2)
    end: {porosity: 0.18}
    max_steps: 2000000
  - name: relax
    kind: relax
    local_damping: 0.7
    end: {unbalanced_force_ratio: 1.0e-3}
    max_steps: 2000000
outputs: {series_every: 200, snapshot_at_start: true, snapshot_at_stage_end: true}
