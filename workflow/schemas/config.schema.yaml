$schema: "http://json-schema.org/draft-07/schema#"
description: >-
  The workflow configuration after loading (workflow/config.yaml + --config, plus the files it
  names): settings = configs/profiles/<profile>.yaml, study = configs/series/study.yaml,
  series_defs = configs/series/<name>.yaml.
type: object
required: [profile, build_dir, series, settings, study, series_defs]
properties:
  profile: {type: string, pattern: "^[A-Za-z0-9_-]+$"}
  build_dir: {type: string}
  series:
    type: array
    items: {enum: [T01, T02, T03, sand]}
    minItems: 1
    uniqueItems: true
  settings:
    type: object
    required: [name, particles, seed, time_scale, safety, cycles, monotonic_max_strain, series_every,
               max_steps, cycles_used_from, threads, specimen_threads, prioritize, render_width, validation, resources,
               accuracy]
    additionalProperties: false
    properties:
      name: {type: string}
      description: {type: string}
      particles: {type: integer, minimum: 50, maximum: 1000000}
      seed: {type: integer, minimum: 0}
      time_scale:
        type: object
        required: [monotonic, cyclic]
        additionalProperties: false
        properties:
          monotonic: {type: number, minimum: 1}
          cyclic: {type: number, minimum: 1}
      cycles:
        type: object
        required: [mhbs, sand]
        additionalProperties: false
        properties:
          mhbs: {type: integer, minimum: 1}
          sand: {type: integer, minimum: 1}
      safety: {type: number, exclusiveMinimum: 0, maximum: 1}
      monotonic_max_strain: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
      series_every:
        type: object
        required: [preparation, monotonic, cyclic]
        additionalProperties: false
        properties:
          preparation: {type: integer, minimum: 1}
          monotonic: {type: integer, minimum: 1}
          cyclic: {type: integer, minimum: 1}
      max_steps:
        type: object
        required: [preparation, shear]
        additionalProperties: false
        properties:
          preparation: {type: integer, minimum: 1}
          shear: {type: integer, minimum: 1}
      cycles_used_from: {type: integer, minimum: 1}
      threads: {type: integer, minimum: 1}
      specimen_threads: {type: integer, minimum: 1}
      prioritize:
        type: array
        items: {type: string, pattern: "^[A-Za-z0-9_./-]+[.]h5$"}
        uniqueItems: true
      render_width: {type: integer, minimum: 64, maximum: 16384}
      validation:
        type: object
        required: [settling_reynolds, terzaghi_seed]
        properties:
          settling_reynolds: {type: array, items: {type: number, exclusiveMinimum: 0}, minItems: 1}
          terzaghi_seed: {type: integer, minimum: 0}
      resources:
        type: object
        required: [mem_mb, runtime_min]
        properties:
          mem_mb: {type: integer, minimum: 100}
          runtime_min: {type: integer, minimum: 1}
      accuracy:
        description: the accuracy_cost sweep; each knob list from most to least accurate
        type: object
        required: [cycles, q_cyc_fraction, floor_perturbations, reference_threads, base, knobs]
        additionalProperties: false
        properties:
          cycles: {type: integer, minimum: 1}
          q_cyc_fraction: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
          reference_threads:
            description: threads of the reference run, which then runs alone and spins at its barriers
            type: integer
            minimum: 1
          floor_perturbations:
            description: the time-step perturbations of the chaos-floor runs (distinct values)
            type: array
            minItems: 3
            uniqueItems: true
            items: {type: number, minimum: 1.0e-4, maximum: 0.01}
          base: {$ref: "#/definitions/knob_values"}
          knobs:
            type: object
            required: [time_scale, safety, particles, fluid, coupling]
            additionalProperties: false
            properties:
              time_scale: {type: array, minItems: 2, items: {type: number, minimum: 1}}
              safety: {type: array, minItems: 2, items: {type: number, exclusiveMinimum: 0, maximum: 1}}
              particles: {type: array, minItems: 2, items: {type: integer, minimum: 50}}
              fluid: {type: array, minItems: 2, items: {type: string, pattern: "^(lumped|grid[0-9]+x[0-9]+)$"}}
              coupling: {type: array, minItems: 2, items: {type: integer, minimum: 1}}
  study:
    type: object
    required: [materials, damping, fluid, mh, bonding, specimen, loading, grid]
    properties:
      specimen:
        type: object
        required: [diameter, ucm, generation_friction, preparation_damping, activation_stress]
      loading:
        type: object
        required: [strain_rate, q_cyc_fraction, monotonic_drainage, liquefaction_strain,
                   liquefaction_p_ratio]
        properties:
          strain_rate: {type: number, exclusiveMinimum: 0}
          q_cyc_fraction: {type: number, exclusiveMinimum: 0, maximum: 1}
          monotonic_drainage: {enum: [drained, undrained]}
      grid:
        type: object
        required: [x, y]
        properties:
          x: {type: integer, minimum: 1}
          y: {type: integer, minimum: 1}
  series_defs:
    type: object
    properties:
      T01: {$ref: "#/definitions/mhbs_series"}
      T02: {$ref: "#/definitions/mhbs_series"}
      T03: {$ref: "#/definitions/mhbs_series"}
      sand:
        type: object
        required: [series, monotonic_sigma_c_MPa, cyclic_sigma_c_MPa]
        properties:
          monotonic_sigma_c_MPa: {type: array, items: {type: number, exclusiveMinimum: 0}}
          cyclic_sigma_c_MPa: {type: array, items: {type: number, exclusiveMinimum: 0}, minItems: 1}
definitions:
  mhbs_series:
    type: object
    required: [series, vary, T_K, S_MH, sigma_c_MPa]
    properties:
      series: {type: string}
      title: {type: string}
      vary: {enum: [T_K, S_MH, sigma_c_MPa]}
      figures: {type: array, items: {type: string}}
      T_K: {type: array, items: {type: number, exclusiveMinimum: 0}, minItems: 1}
      S_MH: {type: array, items: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}, minItems: 1}
      sigma_c_MPa: {type: array, items: {type: number, exclusiveMinimum: 0}, minItems: 1}
  knob_values:
    type: object
    required: [time_scale, safety, particles, fluid, coupling]
    additionalProperties: false
    properties:
      time_scale: {type: number, minimum: 1}
      safety: {type: number, exclusiveMinimum: 0, maximum: 1}
      particles: {type: integer, minimum: 50}
      fluid: {type: string, pattern: "^(lumped|grid[0-9]+x[0-9]+)$"}
      coupling: {type: integer, minimum: 1}
