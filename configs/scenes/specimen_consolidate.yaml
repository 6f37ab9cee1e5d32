# A UCM specimen of the paper's sand (1000 disks, d uniform 6-9 mm, e_p = 0.25, 1:2 box),
# consolidated isotropically to 0.2 MPa and then to 1 MPa (dry: no pore fluid yet).
name: specimen_consolidate
seed: 21
particles:
  source: generate
  count: 1000
  diameter: {min: 6.0e-3, max: 9.0e-3}
effects: [contacts, rolling_resistance, viscous_damping]
stages:
  - name: generate
    kind: generate
    ucm: {layers: 5, undercompaction: 0.15, exponent: 2.0, void_ratio: 0.25, aspect_ratio: 2.0}
    friction: 0.1          # low friction while packing (physics.md §5.2)
    local_damping: 0.7
    max_steps: 20000000
  - name: consolidate_0.2MPa
    kind: consolidate
    stress: 2.0e5
    local_damping: 0.7
    max_steps: 2000000
  - name: consolidate_1MPa
    kind: consolidate
    stress: 1.0e6
    local_damping: 0.7
    max_steps: 2000000
outputs: {series_every: 200}
