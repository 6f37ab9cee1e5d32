# expect: stages.0.inertial_error
name: inertial error limit below the warning limit
particles: {source: generate, count: 100}
walls: {x_min: 0.0, x_max: 0.1, y_min: 0.0, y_max: 0.2}
stages:
  - name: shear
    kind: monotonic
    strain_rate: 1.0e-4
    inertial_warning: 1.0e-2
    inertial_error: 1.0e-3
    end: {axial_strain: 0.1}
