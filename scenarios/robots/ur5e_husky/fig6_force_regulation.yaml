# Fig. 6 (Section IV-D) on the UR5e on the Husky-class base: the paper's force steps 5 to 40 N
# with its admittance gains, as scenarios/paper/fig6_force_regulation.yaml. The same arm
# angles point the tool straight down; on this robot they put the tip at (0.616, -0.133,
# 0.293) m in the base frame (measured with mmsim run), and the table top is 1.1 cm below it:
# its front edge at x = 0.53 m, clear of the chassis (front at 0.495 m; the table top is below
# the deck, so it must stand in front of it).
description: "Fig. 6 on ur5e_husky: force regulation against a table, 5 to 40 N"
duration_s: 40
robot:
  model: ur5e_husky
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
  table: {enabled: true, center_m: [0.83, 0.15], size_m: [0.6, 1.2], height_m: 0.282, friction: 0.3}
