# The study: the ISPH sloshing paper (doi:10.1155/2014/765741) reproduced, METHOD.md sections 5-6.
# Validated against workflow/schemas/config.schema.yaml (descriptions and defaults there).
# This file describes the experiment; threads, memory and cluster live in profiles/.
# config/smoke.yaml overrides the sweep lists and end times for CI.
#
# Runs: A, B, D, E: bc x d0 = 4 each; C: bc x d0 x beta = 12  -> 28 simulations for A-E,
# plus the hydrostatic verification scene (bc x d0 = 4) -> 32 for the paper's study, plus the four
# scenes with real experiments at their own resolutions (bc x d0 = 6 + 6 + 4 + 2) -> 50 in all.

results_dir: results

sweep:
  d0: [0.01, 0.005]            # initial particle spacing (m); the smallest is the reference resolution
  bc: [neumann, dirichlet]     # wall pressure: neumann = the paper's C1, dirichlet = C2
  beta: [0.52, 1.0, 1.25]      # body density ratios (scene C only)
  solver: [jacobi_pcg]         # pressure solvers, for scenes declaring the axis 'solver'

linear_solver: jacobi_pcg      # the paper's Jacobi-preconditioned CG

run_scenes: [A, B, C, D, E, hydrostatic,
             dambreak_koshizuka, dambreak_lobovsky, dambreak_buchner, bouscasse_sway]

output:
  sample_interval: 0.01        # probe sampling (s) = the collected datasets' common time base

select:                        # the run shown where a figure shows one run per scene
  bc: neumann
  beta: 0.52

animate: [C]                   # GIF of the selected finest run of these scenes

# Stability study (workflow/rules/stability.smk): stiff and extreme variants of the paper's scenes, each a
# base scene + solver overrides, at d0 = 0.01 for 3 s of simulated time unless the variant says otherwise
# (4 s for the large amplitudes, 5 s for the 5 % fill, the paper's 85 s for the B pair). Results:
# results/stability/<variant>.nc (+ .log, .benchmark.tsv), results/tables/stability.{csv,md},
# results/figures/stability.{png,pdf}. The reference is 'baseline' (scene A as in the paper: cfl 0.2 with
# dt_max = 1e-3, alpha 0.1, pcg 1e-9, eta^2 = 1e-4 h^2, h/d0 = 1.2). Resonant omegas from linear theory
# w1^2 = g k tanh(k d), k = pi / L (L = 0.6 m): d = 0.03 -> 2.829, d = 0.3 -> 6.864, d = 0.54 -> 7.142 rad/s.
stability:
  d0: 0.01
  end_time: 3.0
  run_variants: [baseline, baseline_C, beta0.1, beta0.1_own, beta3, amp4x, amp8x, fill5, fill90, cfl0.05, cfl0.5, cfl1,
                 alpha0, alpha1, pcg1e-3, eta2_1e-2, h1.0, h1.5, shifting, shifting_amp8x, shifting_fill5,
                 shifting_cfl0.5, shifting_h1.5, B_C1, B_C2]
  warning: {baseline_fraction: 0.1, factor: 3.0, energy_fraction: 0.01}
  variants:
    baseline: {scene: A, description: "Scene A as in the paper (resonant 1 - cos excitation, A = 0.005 m): the reference."}
    baseline_C: {scene: C, description: "Scene C as in the paper (beta = 0.52): the reference of the density-ratio variants."}
    beta0.1: {scene: C, set: {body.density_ratio: 0.1}, description: "Very light body (paper: 0.52-1.25): rides high, large added-mass ratio."}
    beta0.1_own: {scene: C, set: {body.density_ratio: 0.1, numerics.ppe_body_density: own}, description: "The same with the body's own density in the PPE (beyond the paper)."}
    beta3: {scene: C, set: {body.density_ratio: 3.0}, description: "Heavy body: sinks through the water onto the bottom."}
    amp4x: {scene: A, end_time: 4.0, set: {excitation.amplitude: 0.02}, description: "4x the paper's amplitude at resonance: the water hits the roof."}
    amp8x: {scene: A, end_time: 4.0, set: {excitation.amplitude: 0.04}, description: "8x the paper's amplitude at resonance."}
    fill5: {scene: E, end_time: 5.0, set: {fluid.fill_depth: 0.03, excitation.omega: 2.829}, description: "5 % fill (3 particle layers at d0 = 0.01) at its resonance."}
    fill90: {scene: E, set: {fluid.fill_depth: 0.54, excitation.omega: 7.142}, description: "90 % fill at its resonance: roof impacts."}
    cfl0.05: {scene: A, set: {numerics.cfl: 0.05, numerics.dt_max: 0.01}, description: "Small Courant number (dt_max raised so that the CFL limit binds)."}
    cfl0.5: {scene: A, set: {numerics.cfl: 0.5, numerics.dt_max: 0.01}}
    cfl1: {scene: A, set: {numerics.cfl: 1.0, numerics.dt_max: 0.01}, description: "Courant number 1 (dt then also capped by the force number)."}
    alpha0: {scene: A, set: {numerics.alpha: 0.0}, description: "No density-invariance term: pure divergence-free PPE (density drift)."}
    alpha1: {scene: A, set: {numerics.alpha: 1.0}, description: "Full density-invariance weight."}
    pcg1e-3: {scene: A, set: {numerics.pcg_tolerance: 1.0e-3}, description: "Loose pressure solve (paper: 1e-9)."}
    eta2_1e-2: {scene: A, set: {numerics.eta2_over_h2: 0.01}, description: "eta^2 = 0.01 h^2 (the baseline has the paper's 1e-4 h^2)."}
    h1.0: {scene: A, set: {numerics.h_over_d0: 1.0}, description: "Short smoothing length: few neighbours."}
    h1.5: {scene: A, set: {numerics.h_over_d0: 1.5}, description: "Long smoothing length."}
    shifting: {scene: A, set: {numerics.shifting_coefficient: 2.0}, description: "Particle shifting of Lind et al. (2012), A = 2 (beyond the paper)."}
    shifting_amp8x: {scene: A, end_time: 4.0, set: {excitation.amplitude: 0.04, numerics.shifting_coefficient: 2.0}, description: "amp8x with particle shifting."}
    shifting_fill5: {scene: E, end_time: 5.0, set: {fluid.fill_depth: 0.03, excitation.omega: 2.829, numerics.shifting_coefficient: 2.0}, description: "fill5 with particle shifting: does it keep the 3-layer run alive?"}
    shifting_cfl0.5: {scene: A, set: {numerics.cfl: 0.5, numerics.dt_max: 0.01, numerics.shifting_coefficient: 2.0}, description: "cfl0.5 with particle shifting."}
    shifting_h1.5: {scene: A, set: {numerics.h_over_d0: 1.5, numerics.shifting_coefficient: 2.0}, description: "h1.5 with particle shifting."}
    B_C1: {scene: B, end_time: 85.0, set: {numerics.wall_pressure: neumann}, description: "The paper's 85 s low-fill run with C1 (completes in the paper)."}
    B_C2: {scene: B, end_time: 85.0, set: {numerics.wall_pressure: dirichlet}, description: "The same with C2 (diverges in the paper)."}

scenes:
  A:
    file: config/scenes/A_high_fill.yaml
    axes: [bc, d0]
    role: paper
    paper_end_time: 10.0
  B:
    file: config/scenes/B_low_fill.yaml
    axes: [bc, d0]
    role: paper
    paper_end_time: 85.0
  C:
    file: config/scenes/C_floating_body.yaml
    axes: [bc, d0, beta]
    role: paper
    paper_end_time: 10.0
  D:
    file: config/scenes/D_baffle.yaml
    axes: [bc, d0]
    role: paper
    paper_end_time: 10.0
  E:
    file: config/scenes/E_free_sloshing.yaml
    axes: [bc, d0]
    role: paper
    paper_end_time: 10.0
  hydrostatic:
    file: config/scenes/hydrostatic.yaml
    axes: [bc, d0]
    role: verification
    reference: hydrostatic
  # Scenes with real experiments (data/README.md gives the normalisations), each at its own
  # resolutions (sweep); the experiment curves are overlaid and scored (tables/errors.*), and each
  # series' criteria are judged in tables/validation.* (workflow/scripts/validation_table.py).
  dambreak_lobovsky:
    file: config/scenes/dambreak_lobovsky.yaml
    axes: [bc, d0]
    role: validation
    sweep: {d0: [0.02, 0.01, 0.005]}   # H/d0 = 15, 30, 60
    sample_interval: 0.001   # the impact rises in about 2 ms
    reference: experiment
    experiments:   # t = T sqrt(H/g), p = P rho g H with H = 0.3 m
      sensor1: {file: data/reference/lobovsky_2014_H300_sensor1_pysph.csv, label: Lobovsky et al. 2014, time_scale: 0.17488, value_scale: 2943.0,
                criteria: [{kind: arrival, window: [0.0, 4.0], tolerance: 0.1}, {kind: mean, window: [3.0, 4.0]}]}
      sensor3: {file: data/reference/lobovsky_2014_H300_sensor3_pysph.csv, label: Lobovsky et al. 2014, time_scale: 0.17488, value_scale: 2943.0,
                criteria: [{kind: arrival, window: [0.0, 4.0], tolerance: 0.1}, {kind: mean, window: [3.0, 4.0]}]}
      sensor4: {file: data/reference/lobovsky_2014_H300_sensor4_pysph.csv, label: Lobovsky et al. 2014, time_scale: 0.17488, value_scale: 2943.0,
                criteria: [{kind: arrival, window: [0.0, 4.0], tolerance: 0.1}, {kind: mean, window: [3.0, 4.0]}]}
  dambreak_buchner:
    file: config/scenes/dambreak_buchner.yaml
    axes: [bc, d0]
    role: validation
    sweep: {d0: [0.02, 0.01]}   # H/d0 = 30, 60 (0.005 would be 28,800 water particles)
    sample_interval: 0.001
    reference: experiment
    experiments:   # t = T sqrt(H/g), p = P rho g H with H = 0.6 m
      P1: {file: data/reference/buchner_2002_dambreak_P1_trixi.csv, label: Buchner 2002, time_scale: 0.24731, value_scale: 5886.0,
          criteria: [{kind: arrival, window: [0.0, 4.5], tolerance: 0.1}, {kind: mean, window: [3.0, 4.0]}]}
      P2: {file: data/reference/buchner_2002_dambreak_P2_trixi.csv, label: Buchner 2002, time_scale: 0.24731, value_scale: 5886.0,
          criteria: [{kind: arrival, window: [0.0, 6.0], tolerance: 0.1}]}
  tanker_braking:   # the README's example of your own tank ("Your own tank"); add it to run_scenes to run it
    file: config/scenes/tanker_braking.yaml
    axes: [bc, d0]
    role: own
  dambreak_koshizuka:
    file: config/scenes/dambreak_koshizuka.yaml
    axes: [bc, d0]
    role: validation
    sweep: {d0: [0.0146, 0.00973, 0.0073]}   # L/10, L/15, L/20 of the column L = 0.146 m
    sample_interval: 0.005
    reference: experiment
    experiments:   # t = T sqrt(L/(2g)), z = Z L with L = 0.146 m
      front: {file: data/reference/koshizuka_oka_1996_surge_exp_pysph.csv, label: Koshizuka & Oka 1996, time_scale: 0.086264, value_scale: 0.146,
             criteria: [{kind: front, until: 2.5, tolerance: 0.1}]}
  bouscasse_sway:
    file: config/scenes/bouscasse_sway.yaml
    axes: [bc, d0]
    role: validation
    sweep: {d0: [0.005]}   # 6 layers of the 3 cm water; 0.01 would leave 3
    reference: experiment
    experiments:   # t = (t/T) T with T = 2 pi / 2.0949 s; height above the bottom = 0.03 m + eta
      gauge: {file: data/reference/bouscasse_2013_series5_elevation_pysph.csv, label: Bouscasse et al. 2013, time_scale: 2.99928, value_offset: 0.03,
             criteria: [{kind: rms_of_range}]}

figures:
  - {name: fig04_high_fill_P1_P2, kind: time_history, scenes: [A], probes: [P1, P2],
     caption: "Paper figure 4: scene A, P1 pressure and P2 elevation, C1 against C2 at every resolution."}
  - {name: fig06_low_fill_P119_P136, kind: time_history, scenes: [B], probes: [P119, P136],
     caption: "Paper figure 6: scene B, wall pressure at P119 and P136, C1 against C2 at every resolution."}
  - {name: fig08_free_body_baffle, kind: comparison, scenes: [E, C, D], probes: [P3, P4],
     caption: "Paper figure 8: P3 pressure and P4 elevation for free sloshing (E), the floating body (C, selected beta) and the baffle (D); selected wall condition, finest resolution."}
  - {name: fig10_density_ratios, kind: density_ratio, scenes: [C], probes: [P3, P4],
     caption: "Paper figure 10: P3 and P4 for each body density ratio; selected wall condition, finest resolution."}
  - {name: body_motion, kind: body, scenes: [C],
     caption: "Floating body (scene C): centre trajectory, height and angle for each density ratio; selected wall condition, finest resolution."}
  - {name: fig03_snapshots_high_fill, kind: snapshots, scenes: [A],
     caption: "Paper figure 3: scene A particles coloured by pressure at the snapshot times."}
  - {name: fig05_snapshots_low_fill, kind: snapshots, scenes: [B],
     caption: "Paper figure 5: scene B particles coloured by pressure at the snapshot times."}
  - {name: fig07_snapshots_free_body_baffle, kind: snapshots, scenes: [E, C, D],
     caption: "Paper figure 7: free sloshing (E), floating body (C, selected beta) and baffle (D), coloured by pressure."}
  - {name: fig09_snapshots_density_ratios, kind: snapshots, scenes: [C], all_beta: true,
     caption: "Paper figure 9: the floating body at each density ratio, coloured by pressure."}
  - {name: verification_hydrostatic, kind: hydrostatic, scenes: [hydrostatic],
     caption: "Verification: hydrostatic tank, probe pressure against the exact rho0 g (d - y) for every wall condition and resolution."}
