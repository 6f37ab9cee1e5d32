# Common top of every scene; make_scene.py fills name, seed, particles/walls, effects, mh, stages.
name: TEMPLATE
seed: 0
materials: {}
damping: {}
fluid: {}
effects: [contacts, rolling_resistance, viscous_damping, pore_fluid]
outputs: {series_every: 100}
