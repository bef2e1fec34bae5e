# The coarse half of the study: every run at d0 = 0.01 except scene B (85 s; 0.7-0.9 CPU hours a run
# here). Runs land where the full study puts them, so `snakemake -j2` afterwards only adds the rest.
#   snakemake -j2 --configfile config/coarse.yaml -- tables claims
# 14 runs of 10 s (2 s for the hydrostatic tank), 17-150 s each on one core (about 15 minutes on 2).
sweep:
  d0: [0.01]
run_scenes: [A, C, D, E, hydrostatic]
