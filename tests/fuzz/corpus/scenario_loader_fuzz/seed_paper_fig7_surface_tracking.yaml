# Fig. 7 (Section IV-D): surface tracking ("wiping"). The same admittance law and gains as
# Fig. 6 (Kp = diag(1,1,0,1,1,1), Kf = diag(0,0,0.005,0,0,0), Q = I6) while the EE follows the
# paper's ellipse (rx 0.2 m, ry 0.4 m, x-y plane, starting at its -y extreme) on the table, 60 s
# per lap, three laps with increasing desired force (10, 20, 30 N; the paper does not give the
# values). The trajectory starts at t = 0, as in the paper, so the first lap includes the
# approach to the table (1.1 cm).
#
# With these weights (Q = I6 against R = I9) the QP realises only part of the reference twist:
# the EE lags the set-point by ~25 mm and cuts the ellipse's tight ends, 6 mm RMS off the path.
# `--set controller.Q=100` (Table I's weight) gives about 1 mm; see the README.
#
# Placement as Fig. 6: the tool points down, the tip at (1.075, -0.154, 0.601) m; the ellipse
# spans x 0.875..1.275 m and y -0.154..0.646 m, inside the table top (x 0.7..1.5, y -0.45..0.75).
description: "Fig. 7: surface tracking on a table, 3 laps of a 60 s ellipse, 10/20/30 N"
duration_s: 180
robot:
  base: [0, 0, 0]
  arm: [0, -2.3, -1.3, -4.253982, -1.5708, 1.5708]
controller:
  Q: 1
  Kp: [1, 1, 0, 1, 1, 1]
  Kf: [0, 0, 0.005, 0, 0, 0]
task:
  mode: admittance
  trajectory: {type: ellipse, duration_s: 60, laps: 3}
  wrench_schedule:
    - {t_s: 0, wrench: [0, 0, -10, 0, 0, 0]}
    - {t_s: 60, wrench: [0, 0, -20, 0, 0, 0]}
    - {t_s: 120, wrench: [0, 0, -30, 0, 0, 0]}
environment:
  table: {enabled: true, center_m: [1.1, 0.15], size_m: [0.8, 1.2], height_m: 0.59, friction: 0.3}
