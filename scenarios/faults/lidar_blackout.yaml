# Fault scenario: the wide-gates slalom (fig8_slalom_wide_gates.yaml) with the lidar dark
# for 1 s as the base passes the second post.
# Everything else as scenarios/paper/fig8_slalom_wide_gates.yaml.
description: "Lidar blackout, t = 6 to 7 s, on the wide-gates slalom: the controller must keep the posts it remembers, stop once the scan is stale, and not drive into them"
duration_s: 17
robot:
  base: [-2, 0, 0]
  arm: standard
controller:
  Q: [10, 10, 10, 0, 0, 0]
  Kp: 1
  obstacles: {enabled: true, influence_m: 1, safety_m: 0.1, xi_mps: 1, base_radius_m: 0.5}
task:
  trajectory: {type: line, duration_s: 15, line: {offset_m: [4, 0, 0], segments: 1}}
environment:
  obstacles:
    - {position_m: [-1, -0.6], radius_m: 0.1, height_m: 1}
    - {position_m: [0, 0.6], radius_m: 0.1, height_m: 1}
    - {position_m: [1, -0.6], radius_m: 0.1, height_m: 1}
    - {position_m: [2, 0.6], radius_m: 0.1, height_m: 1}
lidar: {method: clusters, inflation_m: 0.01}
faults:
  - {type: lidar_blackout, t_s: 6, duration_s: 1, recovery_s: 4}
