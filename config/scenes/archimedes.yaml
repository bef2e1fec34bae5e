# Archimedes verification: a rectangular body released in still water settles at the draft
# beta * height (beta < 1) or sinks to the bottom and stays there (beta > 1). Exact reference.
# The body is thicker than scene C's (8 particle layers at d0 = 0.01) so that its draft is resolved,
# and twice as wide as high so that a half-density block is upright-stable (w/h > sqrt(6 b (1 - b))).
# Cost: 1,488 particles at d0 = 0.01 (736 water, 624 wall, 128 body); 3 s is 3,000 steps (about 1 min on one core).
name: archimedes
description: Floating body in still water, 0.4 m x 0.3 m tank, 0.2 m water; exact reference (Archimedes).
end_time: 3.0
tank: {length: 0.4, height: 0.3}
fluid: {fill_depth: 0.2}
body: {width: 0.16, height: 0.08, density_ratio: 0.52, center: [0.2, 0.2]}
probes:
  elevation: [{name: level, x: 0.05}]
output: {sample_interval: 0.01}
