# Fig. 8 variant with passable gates (scenarios/paper/fig8_slalom_wide_gates.yaml says why the
# posts are at |y| = 0.6 m) on the Franka Panda (7 DOF) on the Ridgeback: the same course,
# base radius and dampers.
description: "Fig. 8 wide gates on panda_ridgeback"
duration_s: 17
robot:
  model: panda_ridgeback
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
