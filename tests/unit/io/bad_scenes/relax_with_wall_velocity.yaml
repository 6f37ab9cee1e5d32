# expect: stages.1.wall_velocity
name: wall velocity for a relax stage
particles: {source: generate, count: 100}
walls: {x_min: 0.0, x_max: 0.1, y_min: 0.0, y_max: 0.2}
stages:
  - {name: compress, kind: move_walls, wall_velocity: {top: -0.1}, end: {duration: 0.01}}
  - name: settle
    kind: relax
    wall_velocity: {top: -0.1}
    end: {unbalanced_force_ratio: 1.0e-3}
