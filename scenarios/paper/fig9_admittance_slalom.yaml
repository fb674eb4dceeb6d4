# Fig. 9 (Section IV-E): the slalom of Fig. 8 driven only by a force at the EE. Admittance
# control (7) with Kp = 0, Kf = 0.1 I6, Q = I6 and the same dampers and lidar as Fig. 8. The
# virtual human (mm/sim/human.h) holds the tool and walks ahead like a person leading the
# robot: the leader starts at the tool tip and walks 4.5 m straight down the course centre line
# in +x (the EE's start y, between the posts' rows) at 0.3 m/s, a walking pace that keeps the
# hand force below its 40 N saturation while the base keeps up, after 1 s standing still. The
# hand is a 300 N/m, 30 N s/m spring-damper with 1 N tremor (the defaults). 20 s: 1 s wait +
# 15 s walk + 4 s to settle. On this course the base stops at the first gate (the corridor is
# closed, see fig8_slalom.yaml) while the hand pulls at its 40 N limit;
# fig9_admittance_slalom_wide_gates.yaml is the passable variant.
description: "Fig. 9: slalom driven by a human pulling the EE (admittance)"
duration_s: 20
robot:
  base: [-2, 0, 0]
  arm: standard
task:
  mode: admittance
  trajectory: {type: point}
controller:
  Q: 1
  Kp: 0
  Kf: 0.1
  obstacles: {enabled: true, influence_m: 1, safety_m: 0.1, xi_mps: 1, base_radius_m: 0.5}
environment:
  obstacles:
    - {position_m: [-1, -0.5], radius_m: 0.1, height_m: 1}
    - {position_m: [0, 0.5], radius_m: 0.1, height_m: 1}
    - {position_m: [1, -0.5], radius_m: 0.1, height_m: 1}
    - {position_m: [2, 0.5], radius_m: 0.1, height_m: 1}
lidar: {method: clusters, inflation_m: 0.01}
human:
  enabled: true
  path_m: [[4.5, 0, 0]]
  speed_mps: 0.3
  start_time_s: 1
