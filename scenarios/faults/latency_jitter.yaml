# Fault scenario: the wide-gates slalom with each command delayed 1 to 8 control periods
# for 5 s.
# Everything else as scenarios/paper/fig8_slalom_wide_gates.yaml.
description: "Latency jitter, 1 to 8 ticks, t = 5 to 10 s, on the wide-gates slalom: the base must still keep d_s from the posts"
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
  - {type: latency_jitter, t_s: 5, duration_s: 5, max_ticks: 8}
