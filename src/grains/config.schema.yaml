$schema: "https://json-schema.org/draft/2020-12/schema"
description: >-
  Configuration of the Grains-unchained workflow. All physical values are in the paper's reduced
  units: lengths in d, masses in m, time in sqrt(d/g), forces in m g. Write floats with a dot
  (1.0e+4, not 1e4: YAML reads the latter as a string).
type: object
additionalProperties: false
required: [dem, packing]
properties:
  dem:
    type: object
    additionalProperties: false
    description: physics and numerics of every DEM run
    properties:
      contact:
        type: object
        additionalProperties: false
        default: {}
        properties:
          k_n: {type: number, exclusiveMinimum: 0, default: 1.0e+4, description: "normal stiffness [m g / d], > 0"}
          e: {type: number, exclusiveMinimum: 0, maximum: 1, default: 0.86, description: "restitution [1], in (0, 1]"}
          mu: {type: number, minimum: 0, default: 0.1, description: "Coulomb friction, grains and walls [1], >= 0"}
          k_t: {type: [number, "null"], exclusiveMinimum: 0, default: null, description: "tangential stiffness [m g / d]; null: 2/7 k_n"}
          damping_t: {type: number, minimum: 0, default: 0.5, description: "tangential dashpot as a fraction of the normal one [1], >= 0"}
      grains:
        type: object
        additionalProperties: false
        default: {}
        properties:
          n: {type: integer, minimum: 1, default: 7500, description: "number of grains, >= 1"}
          d_sd: {type: number, minimum: 0, default: 0.11, description: "standard deviation of the Gaussian diameters [d], >= 0"}
          d_min: {type: number, exclusiveMinimum: 0, maximum: 1, default: 0.8, description: "smallest diameter [d], in (0, 1]"}
          d_max: {type: number, minimum: 1, default: 1.2, description: "largest diameter [d], >= 1"}
      box:
        type: object
        additionalProperties: false
        default: {}
        properties:
          L_x: {type: number, exclusiveMinimum: 0, default: 10.0, description: "box width along x [d], > 0"}
          L_y: {type: number, exclusiveMinimum: 0, default: 20.0, description: "box width along y [d], > 0"}
          L_z: {type: number, exclusiveMinimum: 0, default: 50.0, description: "box height [d], > 0"}
      focus:
        type: object
        additionalProperties: false
        default: {}
        properties:
          sigma_x: {type: number, exclusiveMinimum: 0, default: 1.0, description: "focal width along x [d], > 0"}
          sigma_y: {type: number, exclusiveMinimum: 0, default: 1.0, description: "focal width along y [d], > 0"}
          sigma_z: {type: number, exclusiveMinimum: 0, default: 2.5, description: "focal depth [d], > 0"}
      numerics:
        type: object
        additionalProperties: false
        default: {}
        properties:
          dt: {type: number, exclusiveMinimum: 0, default: 5.0e-4, description: "time step [sqrt(d/g)], > 0"}
          skin: {type: number, exclusiveMinimum: 0, default: 0.2, description: "Verlet skin [d], > 0"}
          max_dt_fraction: {type: number, exclusiveMinimum: 0, maximum: 0.3, default: 0.05, description: "largest dt as a fraction of the shortest collision time, in (0, 0.3]"}
          max_overlap: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, default: 0.25, description: "largest overlap as a fraction of the smaller radius, in (0, 1)"}
          gravity: {type: number, minimum: 0, default: 1.0, description: "gravity [g], >= 0"}
  packing:
    type: object
    additionalProperties: false
    description: rainfall preparation of the initial packings
    properties:
      seeds:
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: integer, minimum: 0}
        description: "one packing per seed (non-negative integers)"
      rain:
        type: object
        additionalProperties: false
        default: {}
        properties:
          layer: {type: number, exclusiveMinimum: 0, default: 10.0, description: "insertion layer below the top wall [d], > 0"}
          fraction: {type: number, exclusiveMinimum: 0, maximum: 0.3, default: 0.2, description: "volume fraction of an inserted batch, in (0, 0.3]"}
      rest:
        type: object
        additionalProperties: false
        default: {}
        properties:
          max_speed: {type: number, exclusiveMinimum: 0, default: 1.0e-3, description: "largest translational speed at rest [sqrt(g d)], > 0"}
          ke_per_grain: {type: number, exclusiveMinimum: 0, default: 1.0e-8, description: "mean translational kinetic energy per grain at rest [m g d], > 0"}
          check_every: {type: number, exclusiveMinimum: 0, default: 0.25, description: "interval between rest checks [sqrt(d/g)], > 0"}
          hold: {type: integer, minimum: 1, default: 2, description: "consecutive checks that must pass, >= 1"}
          max_time: {type: number, exclusiveMinimum: 0, default: 200.0, description: "give up after this time [sqrt(d/g)], > 0"}
    required: [seeds]
