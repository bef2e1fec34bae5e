# C1 with particle shifting (Lind et al. 2012, numerics.shifting_coefficient = 2), beyond the paper.
# On top of the validation study:
#   snakemake -j2 --configfile config/config.yaml config/validation.yaml config/options/shifting.yaml
# 9 runs into results/options/shifting (README, "Against the real experiments"; docs/verification.md).
results_dir: results/options/shifting
scenes:
  dambreak_koshizuka: {sweep: {bc: [neumann]}, set: {numerics.shifting_coefficient: 2.0}}
  dambreak_lobovsky: {sweep: {bc: [neumann]}, set: {numerics.shifting_coefficient: 2.0}}
  dambreak_buchner: {sweep: {bc: [neumann]}, set: {numerics.shifting_coefficient: 2.0}}
  bouscasse_sway: {sweep: {bc: [neumann]}, set: {numerics.shifting_coefficient: 2.0}}
