# Fault scenario: Fig. 7 surface tracking with the FT reading frozen for 5 s in the
# first lap (10 N).
# Everything else as scenarios/paper/fig7_surface_tracking.yaml.
description: "FT freeze, t = 30 to 35 s (the first lap, 10 N), on Fig. 7: a frozen sensor in contact must be detected and the EE back away"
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
faults:
  - {type: ft_freeze, t_s: 30, duration_s: 5}
