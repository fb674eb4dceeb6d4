# Fig. 6 (Section IV-D): force regulation. The foam-tipped tool points straight down above a
# table and presses on it with a desired force stepping 5, 10, 20, 30, 40 N, each held 8 s
# (the authors' set_desired_force_intervals.py steps 10 N every 30 s; the paper's figure spans
# 5-40 N). Admittance (7) with the paper's gains: Kp = diag(1,1,0,1,1,1),
# Kf = diag(0,0,0.005,0,0,0), Q = I6 (R = I9 is the default).
#
# Placement (not in the paper): the arm's `standard` home with the wrist pitched down (lift
# -2.3, elbow -1.3, wrist 1 chosen so the tool axis is world -z) puts the tip at
# (1.075, -0.154, 0.601) m in the base frame; the table top is 1.1 cm below it, so the run starts
# with the approach, as the real one did. The table is clear of the chassis (front at 0.48 m).
description: "Fig. 6: force regulation against a table, 5 to 40 N"
duration_s: 40
robot:
  base: [0, 0, 0]
  arm: [0, -2.3, -1.3, -4.253982, -1.5708, 1.5708]
controller:
  Q: 1
  Kp: [1, 1, 0, 1, 1, 1]
  Kf: [0, 0, 0.005, 0, 0, 0]
task:
  mode: admittance
  trajectory: {type: point}
  wrench_schedule:
    - {t_s: 0, wrench: [0, 0, -5, 0, 0, 0]}
    - {t_s: 8, wrench: [0, 0, -10, 0, 0, 0]}
    - {t_s: 16, wrench: [0, 0, -20, 0, 0, 0]}
    - {t_s: 24, wrench: [0, 0, -30, 0, 0, 0]}
    - {t_s: 32, wrench: [0, 0, -40, 0, 0, 0]}
environment:
  table: {enabled: true, center_m: [1.1, 0.15], size_m: [0.8, 1.2], height_m: 0.59, friction: 0.3}
