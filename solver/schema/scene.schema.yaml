$schema: "https://json-schema.org/draft/2020-12/schema"
title: ISPH sloshing scene
description: >
  One simulation: tank, water, excitation, optional floating body and baffle, numerics, probes and
  outputs. Lengths in m, times in s, SI units throughout. Every numerical choice the paper leaves open
  has a default here, documented in its description.
type: object
additionalProperties: false
required: [name, tank, fluid, end_time]
properties:
  name: {type: string, pattern: "^[A-Za-z0-9_.-]+$", description: Short identifier of the scene.}
  description: {type: string, default: "", description: "Free text: source, DOI, assumptions."}
  references: {type: string, default: "doi:10.1155/2014/765741", description: DOIs of the sources.}
  end_time: {type: number, exclusiveMinimum: 0, description: Simulated time (s).}
  gravity: {type: number, minimum: 0, default: 9.81, description: "Gravitational acceleration (m s-2), pointing to -y."}
  tank:
    type: object
    additionalProperties: false
    required: [length, height]
    description: Rectangular tank, interior [0, length] x [0, height]; origin at the bottom-left inner corner.
    properties:
      length: {type: number, exclusiveMinimum: 0, description: Inner length (m).}
      height: {type: number, exclusiveMinimum: 0, description: Inner height (m).}
  fluid:
    type: object
    additionalProperties: false
    required: [fill_depth]
    properties:
      rho0: {type: number, exclusiveMinimum: 0, default: 1000.0, description: Reference density (kg m-3).}
      nu: {type: number, minimum: 0, default: 1.0e-6, description: Kinematic viscosity (m2 s-1).}
      fill_depth: {type: number, exclusiveMinimum: 0, description: Still-water depth (m).}
      column_width:
        type: [number, "null"]
        exclusiveMinimum: 0
        default: null
        description: Width of the water column from the left wall (m); null fills the whole tank (a dam break sets it).
      initial_surface_amplitude:
        type: number
        default: 0.0
        description: >
          Amplitude a (m) of an initial first-mode surface tilt, zeta = a cos(pi x / L); 0 for a flat
          surface. Used by the free-oscillation verification.
  excitation:
    type: object
    additionalProperties: false
    default: {type: none}
    description: >
      Horizontal (sway) motion X(t) of the tank. The solver works in the tank frame, where it adds the
      inertial force -X''(t) e_x to every particle; walls stay fixed and pressure is frame independent.
    properties:
      type:
        enum: [none, sine, one_minus_cos, csv]
        default: none
        description: "none; sine: X = A sin(w t); one_minus_cos: X = A (1 - cos(w t)); csv: X(t) from a file."
      amplitude: {type: number, default: 0.0, description: A (m).}
      omega: {type: number, minimum: 0, default: 0.0, description: w (rad s-1).}
      file: {type: [string, "null"], default: null, description: "csv: file with columns time_s, x_m (monotonic time), relative to the scene file."}
      water_at_rest_in:
        enum: [tank, lab]
        default: tank
        description: >
          Frame in which the water (and a body) is at rest at t = 0 (not in the paper). tank: it moves
          with the tank, as if the tank had been moving at X'(0) before the start. lab: it is at rest in the
          laboratory while the tank starts at X'(0) (an impulsive start, as a tank at rest in the lab that
          then follows X = A sin(w t)): in the tank frame every particle starts at -X'(0) e_x. The two
          differ only when X'(0) is not 0 (sine, or a csv whose motion is under way at t = 0).
  body:
    type: [object, "null"]
    default: null
    additionalProperties: false
    required: [width, height, density_ratio, center]
    description: A freely floating rectangular rigid body (Koshizuka's passively moving solid); null for none.
    properties:
      width: {type: number, exclusiveMinimum: 0, description: Horizontal size (m).}
      height: {type: number, exclusiveMinimum: 0, description: Vertical size (m).}
      density_ratio: {type: number, exclusiveMinimum: 0, description: "beta = rho_s / rho0."}
      center:
        type: array
        items: {type: number}
        minItems: 2
        maxItems: 2
        description: Initial centre (x, y) (m).
  baffle:
    type: [object, "null"]
    default: null
    additionalProperties: false
    required: [x, height]
    description: A bottom-mounted vertical baffle made of wall dummy particles; null for none.
    properties:
      x: {type: number, description: Centre line (m).}
      height: {type: number, exclusiveMinimum: 0, description: Height above the bottom (m).}
      thickness: {type: number, exclusiveMinimum: 0, default: 0.02, description: "Thickness (m); the paper does not give it (assumed)."}
  numerics:
    type: object
    additionalProperties: false
    default: {}
    properties:
      d0: {type: number, exclusiveMinimum: 0, default: 0.01, description: Initial particle spacing (m).}
      h_over_d0: {type: number, minimum: 0.8, maximum: 2.0, default: 1.2, description: "Smoothing length h / d0 (not in the paper; 1.2 gives about 40 neighbours)."}
      alpha: {type: number, minimum: 0, maximum: 1, default: 0.1, description: "Density-invariance relaxation coefficient of the PPE (not in the paper; 0.1 chosen by the hydrostatic pre-analysis benchmarks/calibrate_alpha.py, see README)."}
      density_source:
        enum: [both, compression]
        default: both
        description: "Density-invariance term alpha (rho0 - rho_i) / dt^2 for every density error (both, as rebuilt from the paper) or only for compression rho_i > rho0 (kernel deficiency near the free surface then reads as no error)."
      divergence_weight:
        enum: [one, one_minus_alpha]
        default: one
        description: "Weight of the divergence term of the PPE: 1 (Asai et al. as rebuilt) or (1 - alpha) (an MPS variant)."
      wall_velocity:
        enum: [zero, reflect]
        default: zero
        description: "Dummy velocity in the PPE's divergence term: zero (at rest in the tank frame, as the paper states; the water's divergence then sees only half of a wall's flux, the density term makes up the rest) or reflect (the kernel average of the neighbouring water with its normal component reversed, as in Adami et al. 2012: the full flux; see README)."
      wall_pressure:
        enum: [neumann, dirichlet, hydrostatic]
        default: neumann
        description: "C1 neumann: dummy rows with zero source (the paper's proposal); C2 dirichlet: the free-surface test applied to dummies too, p = 0 where kernel-deficient; hydrostatic: dp/dn = rho0 (g - a_tank) . n (beyond the paper)."
      dry_wall_threshold: {type: number, minimum: 0, maximum: 0.5, default: 0.0, description: "C1 and hydrostatic walls: a dummy whose wall face has less than this fraction of a kernel of water or body beside it (0.5 on a wet face) stands behind air and gets p = 0; 0 keeps every dummy an unknown, as the paper states."}
      free_surface_threshold: {type: number, exclusiveMinimum: 0, maximum: 1, default: 0.97, description: "A particle is on the free surface (p = 0) when rho_i < threshold * rho0 (MPS uses 0.97)."}
      free_surface_depth_d0: {type: number, minimum: 0, default: 0.0, description: "Depth below the free surface, in d0, at which a free-surface particle is taken to sit: its Dirichlet pressure is rho0 |g_eff| depth_d0 d0 (0, the paper's, gives p = 0; 0.5 puts the surface half a spacing above the particle row). Beyond the paper."}
      shifting_coefficient: {type: number, minimum: 0, default: 0.0, description: "A of Lind et al. (2012)'s particle shifting, dr = -A h |u| dt grad C, applied to fluid particles after each move (along the surface only on and next to the free surface; velocities corrected to first order); 0 (the paper's scheme) leaves the particles where the flow takes them. Beyond the paper (README)."}
      pressure_gradient:
        enum: [symmetric, plain]
        default: plain
        description: "plain: sum_j V p_j grad W (consistent at a free surface where the missing neighbours have p = 0; the default, because the symmetric form lifts the surface layer off a hydrostatic tank, see README); symmetric: sum_j V (p_i + p_j) grad W (momentum conserving)."
      free_surface_gradient:
        enum: [plain, corrected]
        default: plain
        description: "Pressure gradient of free-surface fluid particles (p = 0; body particles keep the plain form): plain, the form of numerics.pressure_gradient (the surface's one-sided support gives about half the gradient that holds a still surface); corrected, the renormalised difference form M^-1 V sum (p_j - p_i) grad W (exact for a linear pressure on a cut support; beyond the paper, see README)."
      surface_gradient_min_det: {type: number, minimum: 0, maximum: 1, default: 0.05, description: "free_surface_gradient = corrected: a surface particle whose moment matrix V sum grad W (x_j - x_i)^T has a determinant below this (1 in a full support, about 0.25 on a flat surface) keeps the plain gradient."}
      cfl: {type: number, exclusiveMinimum: 0, default: 0.2, description: "Courant number C in dt = C h / u_max."}
      dt_max: {type: number, exclusiveMinimum: 0, default: 1.0e-3, description: Largest time step (s).}
      dt_min: {type: number, exclusiveMinimum: 0, default: 1.0e-7, description: A run whose time step falls below this is stopped as diverged (s).}
      force_number: {type: number, exclusiveMinimum: 0, default: 0.25, description: "dt <= force_number sqrt(h / g_max), g_max = sqrt(g^2 + max |X''|^2) the largest body force over the excitation."}
      viscous_number: {type: number, exclusiveMinimum: 0, default: 0.125, description: "dt <= viscous_number h^2 / nu."}
      linear_solver:
        enum: [jacobi_pcg, amg_pcg, direct]
        default: jacobi_pcg
        description: "jacobi_pcg: the paper's; amg_pcg: pyamg smoothed-aggregation preconditioned CG; direct: sparse LU."
      amg_smoother_blocks: {type: [integer, "null"], minimum: 1, default: null, description: "amg_pcg: the hybrid Gauss-Seidel smoother's blocks of rows (Gauss-Seidel inside a block, Jacobi between blocks, the blocks in parallel); null means one per numba thread (plain Gauss-Seidel on one thread). A run's result depends on this number, not on the threads that run the blocks, so fix it to get the same bits on any thread count."}
      pcg_tolerance: {type: number, exclusiveMinimum: 0, default: 1.0e-9, description: "Relative residual ||b - A p|| / ||b|| at which the pressure solve stops (paper: 1e-9)."}
      pcg_max_iterations: {type: integer, minimum: 1, default: 5000, description: A solve not converged by then stops the run as diverged.}
      eta2_over_h2: {type: number, exclusiveMinimum: 0, default: 1.0e-4, description: "eta^2 / h^2 in the Laplacian (paper: 0.0001; 0.01 is common elsewhere)."}
      dummy_layers: {type: [integer, "null"], minimum: 1, default: null, description: "Wall dummy layers; null means ceil(3 h / d0) (a full kernel support)."}
      ppe_body_density:
        enum: [water, own]
        default: water
        description: "Density a body particle has in the PPE's Laplacian: water (the paper: the same PPE as the fluid, while the corrector moves a body particle by -(1/rho_s) grad p; a body lighter than 0.15-0.35 rho0, depending on its shape, then oscillates step to step and is thrown out of the water, see README) or own (each pair weighted by 2 rho0 / (rho_i + rho_j), consistent with the corrector; beyond the paper)."
      collision_distance: {type: number, minimum: 0, maximum: 1, default: 0.75, description: "Koshizuka's collision model against walls and bodies: a particle closer than this times d0 to a wall particle loses its approaching velocity, a fluid particle as close to a body particle exchanges a rigid-contact impulse with the body, judged against the body's rigid motion (0 turns both off; not in the paper, which is silent on wall penetration). Above 0.5 so that no particle slips between two dummies d0 apart."}
      collision_restitution: {type: number, minimum: 0, maximum: 1, default: 0.2, description: Restitution coefficient of a wall or body collision.}
      collision_normal:
        enum: [pair, wall]
        default: pair
        description: "Direction along which a particle's or a body's approach to a wall particle is removed: pair, the line from the dummy to the particle (Koshizuka's particle-particle contact; over the dummy lattice's bumps it also takes tangential velocity off a particle sliding along a wall, a friction of the lattice, see README); wall, the normal of the wall face the dummy stands behind (as on a flat wall, without the lattice's friction; the viscous no-slip stays, and the baffle's convex top corners and the water-body contacts keep the pair line; beyond the paper)."
      caught_particle:
        enum: [free, wall]
        default: wall
        description: "A fluid particle that a body pushes towards a wall it touches (in a gap too narrow for it): wall, it acts as part of the wall, the body takes the whole impulse of the contact and the particle keeps its velocity; free, it takes its share of the impulse like any other fluid particle, towards the wall, and a body pressed against a wall can push it through (solver.operators.body_collisions). Not in the paper, which is silent on contacts. Used only in a scene with a body."
      max_energy_gain: {type: number, exclusiveMinimum: 0, default: 0.1, description: "A run whose mechanical energy exceeds its start value plus the tank's work by more than this times M g d (fluid mass, gravity, fill depth) is stopped as diverged: energy growing without input."}
      max_density_error: {type: number, exclusiveMinimum: 0, default: 0.5, description: "A run whose largest |rho_i / rho0 - 1| over non-surface fluid exceeds this is stopped as diverged."}
  probes:
    type: object
    additionalProperties: false
    default: {}
    properties:
      dry_below:
        type: number
        minimum: 0
        maximum: 1
        default: 0.1
        description: "A pressure probe whose fluid kernel completeness sum_fluid V W is below this reads 0 (dry: no water at the sensor; a wet wall face has 0.5). Without it a dry wall probe reads the dummies' pressure, which C1 carries up a wall ahead of the water."
      pressure:
        type: array
        default: []
        description: "Pressure points, each {name, x, y} (m, tank frame, inside the tank), e.g. [{name: P1, x: 0.0, y: 0.1}]; Shepard kernel interpolation over fluid, body and wall particles; 0 where dry (probes.dry_below)."
        items:
          type: object
          additionalProperties: false
          required: [name, x, y]
          properties:
            name: {type: string}
            x: {type: number}
            y: {type: number}
      elevation:
        type: array
        default: []
        description: "Wave gauges, each {name, x} (m, tank frame); elevation above the tank bottom where the fluid kernel fraction falls below 0.5."
        items:
          type: object
          additionalProperties: false
          required: [name, x]
          properties:
            name: {type: string}
            x: {type: number}
      front:
        type: array
        default: []
        description: "Surge-front gauges of a dam break, each {name, floor_layer_d0 (default 2), max_gap_d0 (default 2)}: the distance from the left wall (m) to the front of the water running along the floor. The front is the furthest of the fluid particles within floor_layer_d0 * d0 of the floor that belongs to the same connected body of water (particles linked when closer than max_gap_d0 * d0) as the one nearest the left wall (droplets ahead of the bulk do not count; a floor-layer gap bridged by the water above does not cut it short), plus d0 / 2, so that it reads the column width at t = 0."
        items:
          type: object
          additionalProperties: false
          required: [name]
          properties:
            name: {type: string}
            floor_layer_d0: {type: number, exclusiveMinimum: 0, default: 2.0, description: "Height of the floor layer searched, in units of d0."}
            max_gap_d0: {type: number, exclusiveMinimum: 0, default: 2.0, description: "Particles closer than this (in d0) belong to the same body of water."}
  output:
    type: object
    additionalProperties: false
    default: {}
    properties:
      sample_interval: {type: number, exclusiveMinimum: 0, default: 0.01, description: Probe sampling interval (s); the time step lands on every sample time.}
      snapshot_times: {type: array, items: {type: number, minimum: 0}, default: [], description: Times (s) at which all particles are written.}
      diagnostics_every: {type: integer, minimum: 1, default: 1, description: Per-step diagnostics are kept every this many steps.}
