# expect: stages.0.end.porosity
name: porosity of one
particles: {source: generate, count: 10}
walls: {x_min: 0.0, x_max: 0.1, y_min: 0.0, y_max: 0.2}
stages:
  - name: compress
    kind: move_walls
    wall_velocity: {top: -0.1}
    end:
      porosity: 1.0
