$schema: "https://json-schema.org/draft/2020-12/schema"
title: ISPH sloshing study
description: >
  The study: which scenes run, along which sweep axes, and what is made of the results. It describes
  the experiment, not the machine (threads, memory and cluster settings live in profiles/).
  Validated by the Snakefile on load; an unknown key is an error.
type: object
additionalProperties: false
required: [sweep, run_scenes, scenes]
properties:
  results_dir:
    type: string
    default: results
    description: Folder (relative to the repository root) for runs, collected datasets, figures and tables.
  sweep:
    type: object
    additionalProperties: false
    description: The values of each sweep axis. A scene varies only along the axes it declares.
    properties:
      d0:
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: number, exclusiveMinimum: 0, maximum: 0.1}
        description: Initial particle spacings d0 (m); the smallest is the 'finest' resolution.
      bc:
        type: array
        minItems: 1
        uniqueItems: true
        items: {enum: [neumann, dirichlet, hydrostatic]}
        description: "Wall pressure conditions: neumann = the paper's C1, dirichlet = C2, hydrostatic = beyond the paper."
      beta:
        type: array
        uniqueItems: true
        items: {type: number, exclusiveMinimum: 0}
        default: []
        description: Body to fluid density ratios (only for scenes with a body and the axis 'beta').
      solver:
        type: array
        uniqueItems: true
        items: {enum: [jacobi_pcg, amg_pcg, direct]}
        default: [jacobi_pcg]
        description: Pressure solvers (only for scenes declaring the axis 'solver').
  linear_solver:
    enum: [jacobi_pcg, amg_pcg, direct]
    default: jacobi_pcg
    description: Pressure solver of scenes without the 'solver' axis (the paper's Jacobi PCG).
  run_scenes:
    type: array
    minItems: 1
    uniqueItems: true
    items: {type: string}
    description: The scenes (keys of 'scenes') the study runs; a name not declared under 'scenes' is an error.
  output:
    type: object
    additionalProperties: false
    default: {}
    properties:
      sample_interval:
        type: number
        exclusiveMinimum: 0
        default: 0.01
        description: "Probe sampling interval of every run (s), and the common time base of the collected datasets."
  select:
    type: object
    additionalProperties: false
    default: {}
    description: The run shown where a figure shows one run per scene (snapshots, animations, comparisons).
    properties:
      bc: {enum: [neumann, dirichlet, hydrostatic], default: neumann, description: Wall condition of that run.}
      beta: {type: number, exclusiveMinimum: 0, default: 0.52, description: Density ratio of that run (scenes with a body).}
  metrics:
    type: object
    additionalProperties: false
    default: {}
    properties:
      max_shift:
        type: number
        minimum: 0
        default: 0.1
        description: Largest time shift (s) tried for the phase-aligned RMS error.
      smoothing_window:
        type: number
        exclusiveMinimum: 0
        default: 0.1
        description: Moving-average window (s) separating the smooth signal from its oscillation (claim 1).
  cost:
    type: object
    additionalProperties: false
    default: {}
    properties:
      particle_steps_per_second:
        type: number
        exclusiveMinimum: 0
        default: 7.0e+4
        description: >
          Single-thread throughput used to predict run times when no benchmark of a finished run is at
          hand (a rough guess for an unmeasured machine; the study's own runs replace it once they have run).
      predict_for:
        type: string
        default: config/config.yaml
        description: The study config whose cost predict_cost estimates from the runs of the current one.
      safety_factor:
        type: number
        minimum: 1
        default: 3.0
        description: Factor on the predicted run time for the cluster's runtime request.
  stability:
    type: object
    additionalProperties: false
    default: {}
    description: >
      The stability study: stiff and extreme variants of the paper's scenes, each a base scene plus
      solver overrides, run at d0 to its end time; tabulated and plotted by workflow/rules/stability.smk.
    properties:
      d0:
        type: number
        exclusiveMinimum: 0
        maximum: 0.1
        default: 0.01
        description: Initial particle spacing (m) of every variant (a variant's own numerics.d0 in 'set' wins).
      end_time:
        type: number
        exclusiveMinimum: 0
        default: 3.0
        description: Simulated time (s) of a variant without its own end_time.
      run_variants:
        type: array
        uniqueItems: true
        default: []
        items: {type: string}
        description: The variants (keys of 'variants') that run; a name not declared there is an error.
      warning:
        type: object
        additionalProperties: false
        default: {}
        description: >
          The first warning sign of a run: the first step after the baseline window where
          density_error_max or pcg_iterations exceeds 'factor' times its median over the window, or
          (any time) energy_gain exceeds 'energy_fraction' times M g d.
        properties:
          baseline_fraction:
            type: number
            exclusiveMinimum: 0
            maximum: 1
            default: 0.1
            description: The baseline window is the first baseline_fraction of the steps the run made (at least 10 steps).
          factor: {type: number, exclusiveMinimum: 1, default: 3.0, description: Factor on the baseline medians.}
          energy_fraction: {type: number, exclusiveMinimum: 0, default: 0.01, description: "Energy gain threshold over M g d."}
      variants:
        type: object
        default: {}
        description: The variants, keyed by a short name used in paths (results/stability/<name>.nc).
        propertyNames: {pattern: "^[A-Za-z0-9_.-]+$"}
        additionalProperties:
          type: object
          additionalProperties: false
          required: [scene]
          properties:
            scene: {type: string, description: Base scene (a key of 'scenes'); the scene's study settings ('set') apply.}
            set:
              type: object
              default: {}
              description: "Solver overrides key.path -> value (as --set), e.g. numerics.cfl: 1.0; an unknown key is an error."
            end_time:
              type: [number, "null"]
              exclusiveMinimum: 0
              default: null
              description: Simulated time (s); null takes stability.end_time.
            snapshot_times:
              type: array
              items: {type: number, minimum: 0}
              default: []
              description: Particle snapshot times (s) to keep (none by default).
            description: {type: string, default: "", description: What the variant probes and why these values.}
  animate:
    type: array
    default: []
    items: {type: string}
    description: Scenes of which to animate the selected run's particle snapshots (GIF) as part of 'all'.
  figures:
    type: array
    default: []
    description: >
      The figures. A figure is drawn only when all its scenes are in run_scenes. Validation scenes
      (role validation) and a user's own scenes (role own) also get one time-history figure each, automatically.
    items:
      type: object
      additionalProperties: false
      required: [name, kind, scenes]
      properties:
        name: {type: string, pattern: "^[A-Za-z0-9_.-]+$", description: File stem under figures/.}
        kind:
          enum: [time_history, comparison, density_ratio, body, snapshots, hydrostatic]
          description: >
            time_history: every wall condition and resolution of one scene; comparison: the selected run
            of several scenes; density_ratio: each beta of one body scene; body: body trajectory and angle;
            snapshots: particles coloured by pressure at the snapshot times; hydrostatic: probes against
            the exact hydrostatic pressure.
        scenes: {type: array, minItems: 1, items: {type: string}}
        probes: {type: array, items: {type: string}, default: [], description: Probes/gauges shown; empty = all.}
        caption: {type: string, default: "", description: Caption in the report.}
        all_beta: {type: boolean, default: false, description: "snapshots: one row per density ratio."}
  scenes:
    type: object
    minProperties: 1
    description: The scene catalogue, keyed by the short name used in paths and in data/experiments/<scene>_<probe>.csv.
    propertyNames: {pattern: "^[A-Za-z0-9_]+$"}
    additionalProperties:
      type: object
      additionalProperties: false
      required: [file, axes, role]
      properties:
        file: {type: string, description: Scene YAML (relative to the repository root).}
        axes:
          type: array
          uniqueItems: true
          items: {enum: [bc, d0, beta, solver]}
          description: The sweep axes that apply to this scene ('beta' only with a body).
        role:
          enum: [paper, verification, validation, own]
          description: "paper: reproduces a figure of the paper; verification: exact reference; validation: experiment data; own: a user's tank (scored against its finest run, one time-history figure of every probe)."
        reference:
          enum: [finest, experiment, hydrostatic]
          default: finest
          description: >
            Reference of the error tables: finest = the finest-resolution run of the selected wall
            condition (experiment files take precedence when present); hydrostatic = the exact
            p = rho0 g (d - y) and elevation d.
        sweep:
          type: object
          additionalProperties: false
          default: {}
          description: >
            This scene's own values of some sweep axes, replacing the study's 'sweep' lists for it (a
            dam break's resolutions are fractions of its column, a 3 cm shallow layer needs d0 <= 5 mm).
          properties:
            d0: {$ref: "#/properties/sweep/properties/d0"}
            bc: {$ref: "#/properties/sweep/properties/bc"}
            beta: {$ref: "#/properties/sweep/properties/beta"}
            solver: {$ref: "#/properties/sweep/properties/solver"}
        end_time:
          type: [number, "null"]
          exclusiveMinimum: 0
          default: null
          description: Simulated time (s); null keeps the scene file's.
        paper_end_time:
          type: [number, "null"]
          default: null
          description: The paper's simulated time (s); claims needing a longer run than configured are 'not measurable'.
        sample_interval:
          type: [number, "null"]
          exclusiveMinimum: 0
          default: null
          description: "Probe sampling (s) of this scene's runs and of its collected time base; null takes output.sample_interval (the dam breaks need 1 ms: an impact rises in about 2 ms)."
        snapshot_times:
          type: [array, "null"]
          items: {type: number, minimum: 0}
          default: null
          description: Particle snapshot times (s); null keeps the scene file's. Times after end_time are dropped.
        set:
          type: object
          default: {}
          description: Further solver overrides (key.path -> value), e.g. numerics.alpha.
        experiments:
          type: object
          default: {}
          description: >
            Experimental series per probe. Without an entry, data/experiments/<scene>_<probe>.csv
            (columns time_s,value in s and SI units) is used when it exists.
          additionalProperties:
            type: object
            additionalProperties: false
            required: [file]
            properties:
              file: {type: string, description: CSV with '#' comment lines and a two-column header.}
              label: {type: string, default: experiment}
              time_scale: {type: number, exclusiveMinimum: 0, default: 1.0, description: "t = time_scale * column 1 + time_shift (s)."}
              time_shift: {type: number, default: 0.0}
              value_scale: {type: number, default: 1.0, description: "value = value_scale * column 2 + value_offset (SI)."}
              value_offset: {type: number, default: 0.0}
              criteria:
                type: array
                default: []
                description: >
                  What the validation table (tables/validation.*) judges on this series, in the CSV's own
                  units: arrival (first rise through 50 % of the largest value within window), front
                  (worst relative error at the experiment's points up to until), mean (time mean over
                  window), rms_of_range (rms error over the experiment's span / its range). Met when the
                  relative error is within tolerance (null: reported only). workflow/scripts/validation_table.py.
                items:
                  type: object
                  additionalProperties: false
                  required: [kind]
                  properties:
                    kind: {enum: [arrival, front, mean, rms_of_range]}
                    window: {type: array, items: {type: number}, minItems: 2, maxItems: 2}
                    until: {type: number}
                    tolerance: {type: [number, "null"], exclusiveMinimum: 0, default: null}
                  allOf:
                    - if: {properties: {kind: {enum: [arrival, mean]}}}
                      then: {required: [window]}
                    - if: {properties: {kind: {const: front}}}
                      then: {required: [until]}
