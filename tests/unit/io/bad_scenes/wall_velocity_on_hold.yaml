# expect: stages.0.wall_velocity
name: wall velocity on a hold stage
particles: {source: generate, count: 100}
walls: {x_min: 0.0, x_max: 0.1, y_min: 0.0, y_max: 0.2}
stages:
  - {name: rest, kind: hold, wall_velocity: {top: -0.1}, end: {duration: 0.01}}
