# The exact wall condition dp/dn = rho (g - a_wall) . n (numerics.wall_pressure = hydrostatic), beyond the paper.
# On top of the validation study:
#   snakemake -j2 --configfile config/config.yaml config/validation.yaml config/options/exact_wall.yaml
# 9 runs into results/options/exact_wall (README, "Against the real experiments"; docs/verification.md).
results_dir: results/options/exact_wall
scenes:
  dambreak_koshizuka: {sweep: {bc: [hydrostatic]}}
  dambreak_lobovsky: {sweep: {bc: [hydrostatic]}}
  dambreak_buchner: {sweep: {bc: [hydrostatic]}}
  bouscasse_sway: {sweep: {bc: [hydrostatic]}}
