# The validation study: the scenes with real experiments (data/README.md), each at its own resolutions
# (the catalogue's per-scene sweep in config/config.yaml) with C1 and C2, scored against the experiment
# in results/validation/tables/errors.md and results/validation/figures/error_vs_walltime.png.
#   snakemake -j2 --configfile config/config.yaml config/validation.yaml -- tables
# 18 runs: Koshizuka & Oka front at d0 = L/10, L/15, L/20; Lobovsky H300 at 0.02, 0.01, 0.005;
# Buchner at 0.02, 0.01; Bouscasse series 5 at 0.005; each with C1 and C2.
results_dir: results/validation
run_scenes: [dambreak_koshizuka, dambreak_lobovsky, dambreak_buchner, bouscasse_sway]
stability: {run_variants: []}
