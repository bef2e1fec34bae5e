# Reduced study for CI: coarse resolutions, two density ratios, short end times; every rule runs once.
# Used on top of config/config.yaml:  snakemake --configfile config/smoke.yaml
# Its results go to results/smoke/ so they never mix with the study's.

results_dir: results/smoke

sweep:
  d0: [0.02, 0.015]            # the baffle (0.02 m) needs d0 <= its thickness
  bc: [neumann, dirichlet]
  beta: [0.52, 1.25]

select:
  beta: 0.52

# the paper's scenes, the hydrostatic verification and one validation scene (a few seconds a run)
run_scenes: [A, B, C, D, E, hydrostatic, dambreak_koshizuka]

scenes:
  A: {end_time: 0.5, snapshot_times: [0.25, 0.5]}
  B: {end_time: 0.5, snapshot_times: [0.25, 0.5]}
  C: {end_time: 0.5, snapshot_times: [0.25, 0.5]}
  D: {end_time: 0.4, snapshot_times: [0.2, 0.4]}
  E: {end_time: 0.4, snapshot_times: [0.2, 0.4]}
  hydrostatic: {end_time: 0.3}
  dambreak_koshizuka: {sweep: {d0: [0.0292, 0.0146]}}   # L/5, L/10; the surge front to T = 3

stability:                     # two cheap variants so that CI runs the stability rules, and B_C1 cut to
  d0: 0.02                     # the smoke's B (the study's B at the stability d0): it reads that run
  end_time: 0.3
  run_variants: [alpha0, cfl1, B_C1]
  variants:
    B_C1: {end_time: 0.5}
