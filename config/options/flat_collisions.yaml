# C1 with wall collisions along the dummy's face normal (numerics.collision_normal = wall), beyond the paper.
# On top of the validation study:
#   snakemake -j2 --configfile config/config.yaml config/validation.yaml config/options/flat_collisions.yaml
# 9 runs into results/options/flat_collisions (README, "Against the real experiments"; docs/verification.md).
results_dir: results/options/flat_collisions
scenes:
  dambreak_koshizuka: {sweep: {bc: [neumann]}, set: {numerics.collision_normal: wall}}
  dambreak_lobovsky: {sweep: {bc: [neumann]}, set: {numerics.collision_normal: wall}}
  dambreak_buchner: {sweep: {bc: [neumann]}, set: {numerics.collision_normal: wall}}
  bouscasse_sway: {sweep: {bc: [neumann]}, set: {numerics.collision_normal: wall}}
