# expect: stages.0.end
name: move_walls without an end criterion
particles: {source: generate, count: 100}
walls: {x_min: 0.0, x_max: 0.1, y_min: 0.0, y_max: 0.2}
stages:
  - name: compress
    kind: move_walls
    wall_velocity: {top: -0.5}
    end: {unbalanced_force_ratio: 1.0e-3}
