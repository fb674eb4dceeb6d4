# The authors' dynamic variant of the Fig. 8 slalom (docs/sources.md §5.4, not in the paper's
# figures): two posts of radius 0.1 m start at (0.5, -0.5) and (1.5, 0.5) m and move at
# vx = -0.1 m/s, towards the robot, which follows the Fig. 8 line (4 m in +x in 15 s, Q =
# 10 diag(1, 1, 1, 0, 0, 0), Kp = I6) from (-2, 0, 0).
#
# The posts are the paper's course's spacing (1 m in x, 1 m in y: a gate too narrow for the
# base circle, fig8_slalom.yaml), closing on the base at 0.1 m/s. With lidar.track_velocity
# the memory estimates their velocity and the dampers (8) bound the approach speed relative to
# it, so the base yields: it gives way, backing off as the gate comes on, and no post touches
# it. safety_m = 0.15 m instead of the paper's 0.1 m: the chassis corners reach 0.62 m from the
# centre, beyond r_b + 0.1 m, and a post that keeps coming presses the base onto d_s (with the
# circle model, the default footprint, d_s must cover the corners).
description: "Authors' dynamic slalom: two posts closing at 0.1 m/s on the Fig. 8 line"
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
    - {position_m: [0.5, -0.5], radius_m: 0.1, height_m: 1, velocity_mps: [-0.1, 0]}
    - {position_m: [1.5, 0.5], radius_m: 0.1, height_m: 1, velocity_mps: [-0.1, 0]}
lidar: {method: clusters, inflation_m: 0.01, track_velocity: true}
