# A small bonded cyclic test with every recorder (issue 6 end-to-end): UCM specimen, isotropic
# consolidation, MH bonds, two undrained-free (dry) cycles at q_cyc = 0.1 MPa.
name: recorders_e2e
seed: 5
particles:
  source: generate
  count: 150
  diameter: {min: 6.0e-3, max: 9.0e-3}
effects: [contacts, rolling_resistance, viscous_damping, bonds]
stages:
  - {name: generate, kind: generate, friction: 0.1, local_damping: 0.7, ucm: {layers: 3}, max_steps: 20000000}
  - {name: consolidate, kind: consolidate, stress: 2.0e5, local_damping: 0.7, max_steps: 2000000}
  - {name: activate, kind: activate_bonds, bonding: {saturation: 0.1, min_thickness_floor: 5.0e-4}}
  - name: cyclic
    kind: cyclic
    strain_rate: 1.6667e-4
    time_scale: 1000
    stress: 2.0e5
    amplitude: value
    q_cyc: 1.0e5
    end: {cycles: 2}
    max_steps: 20000000
outputs:
  series_every: 100
  snapshot_at_strains: [1.0e-5]
  snapshot_at_times: [0.0]
  record: [force_chains, fabric, apr, bond_rates, saturation, energy]
  fabric: {bins: 12}
  apr: {cells: [4, 8]}
