# Scene B: low fill (d = 0.2 H) in a rectangular tank at resonance, after Rafiee et al. (2011), as in
# the paper's section 2 / figures 1(b), 5, 6 (doi:10.1155/2014/765741). 85 s long.
# Stated: x = A sin w t, A = 0.1 m, w = 3.116 rad/s, d = 0.2 H, simulated to t = 85 s.
# Derived: L x H = 1.3 x 0.9 m with d = 0.18 m gives exactly w1 = 3.116 rad/s.
# Assumed (figure-only in the paper): P119 and P136 on the left wall, 0.12 m and 0.2 m above the
# bottom (the run-up and impact zone of the travelling bore).
# Cost: 4,164 particles at d0 = 0.01 (2,340 water) and 12,944 at d0 = 0.005; 85 s is 85,000 or more steps.
# Measured (README's claims, docs/claims.md): d0 = 0.01 jacobi_pcg, one thread a run, two at a time, job wall time:
# C1 1,578 s, C2 1,222 s (122,911 and 120,272 steps; 3,214 and 2,552 s before the speed-ups);
# d0 = 0.005 amg_pcg, outside the study, resumed across sessions: C1 30,175 s of solver wall time
# (298,747 steps, one thread, mostly beside another run), C2 38,380 s (289,129 steps, one or two threads).
name: B_low_fill
description: Low fill sloshing at resonance, 1.3 m x 0.9 m tank, 0.18 m water (Rafiee et al. 2011 set-up).
end_time: 85.0
tank: {length: 1.3, height: 0.9}
fluid: {fill_depth: 0.18}
excitation: {type: sine, amplitude: 0.1, omega: 3.116}
probes:
  pressure: [{name: P119, x: 0.0, y: 0.12}, {name: P136, x: 0.0, y: 0.2}]
  elevation: [{name: left, x: 0.05}]
output: {sample_interval: 0.01, snapshot_times: [0.5, 1.3, 1.8, 2.2, 2.5, 2.8, 40.0, 85.0]}
