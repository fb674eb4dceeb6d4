# Fault scenario: random course 0 of the robustness test (CourseOverride(0) in
# tests/scenario/figures/obstacle_experiments_test.cc, written out as posts), lidar noise on, with 8
# ghost returns per scan inside the influence distance for 4 s. Everything else as
# scenarios/paper/fig8_slalom.yaml.
description: "Lidar ghosts, 8 spurious returns per scan, t = 5 to 9 s, on a random course: ghosts must not stop the robot for long"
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
    - {position_m: [-0.759, -0.9122], radius_m: 0.0939, height_m: 1}
    - {position_m: [-0.0606, 0.553], radius_m: 0.1189, height_m: 1}
    - {position_m: [0.8737, -0.9548], radius_m: 0.0594, height_m: 1}
    - {position_m: [2.1014, 0.9558], radius_m: 0.0793, height_m: 1}
lidar: {method: clusters, inflation_m: 0.01, noise: true}
faults:
  - {type: lidar_ghosts, t_s: 5, duration_s: 4, count: 8}
