# expect: stages.0.end
name: relax without an end criterion
particles: {source: generate, count: 100}
walls: {x_min: 0.0, x_max: 0.1, y_min: 0.0, y_max: 0.2}
stages:
  - name: settle
    kind: relax
    end: {porosity: 0.2}
