# expect: time_step.value
name: a fixed step above the damped slip mode's limit of the smallest disks (7.4e-6 s here; the undamped limit is 9.7e-6 s)
particles: {source: generate, count: 40, diameter: {min: 6.0e-3, max: 9.0e-3}}
walls: {x_min: 0.0, x_max: 0.1, y_min: 0.0, y_max: 0.1}
effects: [contacts, viscous_damping]
damping: {restitution: 0.5}
time_step: {mode: fixed, value: 8.5e-6}
stages:
  - {name: settle, kind: relax, end: {duration: 1.0e-5}}
