# Fig. 9 variant (not in the paper): fig9_admittance_slalom.yaml with every post 0.1 m farther
# from the line, at |y| = 0.6 m (a 0.15 m corridor for the base circle instead of the paper
# course's 14 mm; see fig8_slalom_wide_gates.yaml). The same human, gains and lidar.
description: "Fig. 9 variant: the human-driven slalom with the posts at |y| = 0.6 m (passable gates)"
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
    - {position_m: [-1, -0.6], radius_m: 0.1, height_m: 1}
    - {position_m: [0, 0.6], radius_m: 0.1, height_m: 1}
    - {position_m: [1, -0.6], radius_m: 0.1, height_m: 1}
    - {position_m: [2, 0.6], radius_m: 0.1, height_m: 1}
lidar: {method: clusters, inflation_m: 0.01}
human:
  enabled: true
  path_m: [[4.5, 0, 0]]
  speed_mps: 0.3
  start_time_s: 1
