# Only the scenes with real experiments (data/README.md), each at its own resolutions (the
# catalogue's per-scene sweep in config/config.yaml) with C1 and C2: 18 runs, about 15 minutes on 2 cores.
#   snakemake -j2 --configfile config/config.yaml config/validation.yaml
# Koshizuka & Oka front at d0 = L/10, L/15, L/20; Lobovsky H300 at 0.02, 0.01, 0.005; Buchner at 0.02,
# 0.01; Bouscasse series 5 at 0.005. The runs land where the full study puts them; the tables and
# figures then cover these scenes only (tables/validation.*, figures/validation_vs_walltime.*) until
# the full study is run.
run_scenes: [dambreak_koshizuka, dambreak_lobovsky, dambreak_buchner, bouscasse_sway]
stability: {run_variants: []}
