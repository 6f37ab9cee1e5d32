# Only the required keys: everything else takes its default.
name: minimal
particles: {source: generate, count: 100}
walls: {x_min: 0.0, x_max: 0.1, y_min: 0.0, y_max: 0.2}
stages:
  - name: settle
    end: {unbalanced_force_ratio: 1.0e-3}
