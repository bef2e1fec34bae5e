# The quiet still-tank combination: exact wall, corrected surface gradient, symmetric pressure gradient (alpha 0.1), beyond the paper.
# On top of the validation study:
#   snakemake -j2 --configfile config/config.yaml config/validation.yaml config/options/quiet.yaml
# 9 runs into results/options/quiet (README, "Against the real experiments"; docs/verification.md).
results_dir: results/options/quiet
scenes:
  dambreak_koshizuka: {sweep: {bc: [hydrostatic]}, set: {numerics.free_surface_gradient: corrected, numerics.pressure_gradient: symmetric}}
  dambreak_lobovsky: {sweep: {bc: [hydrostatic]}, set: {numerics.free_surface_gradient: corrected, numerics.pressure_gradient: symmetric}}
  dambreak_buchner: {sweep: {bc: [hydrostatic]}, set: {numerics.free_surface_gradient: corrected, numerics.pressure_gradient: symmetric}}
  bouscasse_sway: {sweep: {bc: [hydrostatic]}, set: {numerics.free_surface_gradient: corrected, numerics.pressure_gradient: symmetric}}
