# Dam break, impact pressure: Buchner 2002, "Green water on ship-type offshore structures", PhD
# thesis, TU Delft / MARIN (no DOI); curves as shown in Marrone, Antuono, Colagrossi, Colicchio,
# Le Touze & Graziani 2011, CMAME 200:1526-1542 (doi:10.1016/j.cma.2010.12.016).
# Reference: data/reference/buchner_2002_dambreak_P{1,2}_trixi.csv (TrixiParticles.jl digitisation);
# t sqrt(g / H), p / (rho g H), H = 0.6 m.
# Stated: column H = 0.6 m high, W = 2H = 1.2 m long, against the left wall; tank 5.366 H = 3.2196 m.
# Assumed: tank height 3H = 1.8 m (PySPH's Buchner example and the Colagrossi & Landrini 2003 domain;
#   not given in the source; here a closed lid, the run-up does not reach it before t sqrt(g/H) = 7.5);
#   probes are points at the sensor centres y = 0.160 and 0.584 m on the right wall face (Trixi /
#   Adami et al. place a 9 mm tall numerical sensor with its top at these heights instead; the
#   experimental transducer size is not given); instant gate removal.
# sample_interval = 1 ms to resolve the impact; end_time 1.9 s covers the data (t sqrt(g/H) <= 7.52).
# Cost (measured in the study, 2026-12-15, jacobi_pcg, to 1.9 s, C1 / C2 job wall time): d0 = 0.02:
#   1,800 water + 2,072 wall particles, 1,931 / 2,063 steps, 33 / 21 s; d0 = 0.01: 7,200 water +
#   4,080 wall, 4,068 / 4,554 steps (CFL at u ~ 4.8 m/s), 345 / 267 s.
name: dambreak_buchner
description: >
  Dam break after Buchner (2002) as in Marrone et al. (2011): column 1.2 m x 0.6 m in a 3.2196 m x
  1.8 m tank (height assumed); wall pressure at P1 (y = 0.160 m) and P2 (y = 0.584 m), right wall.
references: "doi:10.1016/j.cma.2010.12.016 (Buchner 2002 PhD thesis, TU Delft, no DOI)"
end_time: 1.9
tank: {length: 3.2196, height: 1.8}
fluid: {fill_depth: 0.6, column_width: 1.2}
numerics: {d0: 0.02}
probes:
  pressure:
    - {name: P1, x: 3.2196, y: 0.160}
    - {name: P2, x: 3.2196, y: 0.584}
output: {sample_interval: 0.001, snapshot_times: [0.4, 0.8, 1.2, 1.6]}
