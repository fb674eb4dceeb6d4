# A post approaching head-on: the Fig. 8 line (4 m in +x in 15 s from (-2, 0, 0)), and a post of
# radius 0.1 m coming down the same line from (2.5, 0) m at 0.3 m/s, towards the robot.
# It is 0.45 m tall: seen by the lidar (0.26 m up) and above the chassis (0.33 m), but below
# the arm, which reaches 1.7 m ahead of the base along the EE's line. Only the arm's own
# dampers (controller.arm_avoidance, off here as by default) keep the arm off a post: without
# them a 1 m post coming down the line meets the forearm while the chassis keeps clear
# (moving_obstacle_experiments_test.cc pins it).
#
# A static-world controller stops the base at d_s and is then run into: the damper (8) with a
# still obstacle only makes the base back off in proportion to how far inside d_s it is (xi
# (d_s - d)/(d_i - d_s) = 0.3 m/s only at d = d_s - 0.26 m); measured with
# lidar.track_velocity=false, the post pressed the base 5 cm inside d_s and touched the chassis
# by 7 mm before the base slipped aside, in 10 of 10 runs. With
# lidar.track_velocity the bound is on the approach speed relative to the post's estimated
# velocity, so the base backs off (or steps aside) at the post's pace while still outside
# d_s. safety_m = 0.15 m covers the chassis corners (see slalom_dynamic.yaml).
description: "A post coming head-on down the Fig. 8 line at 0.3 m/s"
duration_s: 17
robot:
  base: [-2, 0, 0]
  arm: standard
controller:
  Q: [10, 10, 10, 0, 0, 0]
  Kp: 1
  obstacles: {enabled: true, influence_m: 1, safety_m: 0.15, xi_mps: 1, base_radius_m: 0.5}
task:
  trajectory: {type: line, duration_s: 15, line: {offset_m: [4, 0, 0], segments: 1}}
environment:
  obstacles:
    - {position_m: [2.5, 0], radius_m: 0.1, height_m: 0.45, velocity_mps: [-0.3, 0]}
lidar: {method: clusters, inflation_m: 0.01, track_velocity: true}
