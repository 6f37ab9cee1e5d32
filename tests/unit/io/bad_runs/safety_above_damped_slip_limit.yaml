# expect: time_step.safety
name: a safety the contact dashpots make unstable (the slip mode of two touching disks, above 0.76)
particles: {source: generate, count: 40, diameter: {min: 6.0e-3, max: 9.0e-3}}
walls: {x_min: 0.0, x_max: 0.1, y_min: 0.0, y_max: 0.1}
effects: [contacts, viscous_damping]
damping: {restitution: 0.5}
time_step: {safety: 0.8}
stages:
  - {name: settle, kind: relax, end: {duration: 1.0e-5}}
