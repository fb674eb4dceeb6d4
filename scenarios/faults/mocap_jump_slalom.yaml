# Fault scenario: mocap jump of 0.3 m sideways, t = 6 to 7 s, on the wide-gates slalom: the jump must be rejected and the base stop, not swerve into a post
# Everything else as scenarios/paper/fig8_slalom_wide_gates.yaml.
description: "Mocap jump of 0.3 m sideways, t = 6 to 7 s, on the wide-gates slalom: the jump must be rejected and the base stop, not swerve into a post"
duration_s: 20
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
  - {type: mocap_jump, t_s: 6, duration_s: 1, offset: [0, 0.3, 0], recovery_s: 4}
