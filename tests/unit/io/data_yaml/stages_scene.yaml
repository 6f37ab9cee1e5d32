# Every stage kind of a UCM run and every stage key, with values different from their defaults
# where they have one (test_scene_yaml.cpp). The tests copy this file next to a stand-in
# monotonic.h5 (q_f_from must name an existing file; only its existence is checked here).
name: stages demo
seed: 7
particles:
  source: generate
  count: 400
  diameter: {min: 6.0e-3, max: 9.0e-3}
servo: {alpha: 0.4, max_velocity: 0.02}
stages:
  - name: gen
    kind: generate
    ucm: {layers: 8, undercompaction: 0.2, exponent: 1.5, void_ratio: 0.3, aspect_ratio: 1.5}
    friction: 0.1
    local_damping: 0.7
    max_steps: 5000000
  - name: iso
    kind: consolidate
    stress: 1.0e6
    stress_tolerance: 0.01
    local_damping: 0.7
    end: {unbalanced_force_ratio: 1.0e-4}
  - name: shear
    kind: monotonic
    strain_rate: 1.667e-4
    time_scale: 1000
    stress: 1.0e6
    inertial_warning: 2.0e-3
    inertial_error: 2.0e-2
    end: {axial_strain: 0.1, past_peak: true}
  - name: cyc
    kind: cyclic
    strain_rate: 1.667e-4
    time_scale: 1000
    amplitude: fraction_of_qf
    q_cyc_fraction: 0.8333
    q_f_from: monotonic.h5
    liquefaction_strain: 0.04
    liquefaction_p_ratio: 0.1
    end: {cycles: 5, liquefaction: true}
  - name: cyc_qf
    kind: cyclic
    strain_rate: 2.0e-4
    q_f: 2.5e6
    end: {cycles: 3, liquefaction: false}
  - name: cyc_value
    kind: cyclic
    strain_rate: 2.0e-4
    stress: 5.0e5
    amplitude: value
    q_cyc: 8.0e5
  - name: cyc_csr
    kind: cyclic
    strain_rate: 2.0e-4
    amplitude: stress_ratio
    stress_ratio: 0.2
    end: {duration: 0.5, min_duration: 0.01}
  - name: rest
    kind: hold
    stress: 1.0e6
    end: {duration: 0.01}
  - name: still
    kind: hold
    end: {duration: 0.02, unbalanced_force_ratio: 1.0e-5}
