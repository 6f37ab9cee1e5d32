# expect: stages.0.end
name: cyclic stage with no cycle limit and no liquefaction criterion
particles: {source: generate, count: 100}
walls: {x_min: 0.0, x_max: 0.1, y_min: 0.0, y_max: 0.2}
stages:
  - name: cyc
    kind: cyclic
    strain_rate: 1.0e-4
    q_f: 2.0e6
    end: {cycles: 0, liquefaction: false, duration: 1.0}
