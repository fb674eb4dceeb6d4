# Fig. 10 (Section IV-F): manipulability maximisation. The Figure 8 trajectory of Table I (y-z
# plane, r = 0.25 m, 30 s) tracked in full pose with Kp = Q = I6 (R = I9), for a sweep of the
# weight w with the Objective (11) and the Constraint (12) formulation. This file is the sweep's
# base (w = 0); `mmsim reproduce` runs it for mode in {objective, constraint} x w in
# {0, 10, 100, 300, 1000, 3000, 10000} (the paper gives no values; see the grid in
# reproduce.yaml), and by hand:
#   mmsim sweep scenarios/paper/fig10_manipulability.yaml \
#     --param controller.manipulability.mode=objective,constraint \
#     --param controller.manipulability.weight=0,10,100,300,1000,3000,10000
description: "Fig. 10: manipulability maximisation, Figure 8 trajectory, Kp = Q = I6"
controller:
  Q: 1
  Kp: 1
  manipulability: {mode: objective, weight: 0}
task:
  trajectory: {type: figure8}
