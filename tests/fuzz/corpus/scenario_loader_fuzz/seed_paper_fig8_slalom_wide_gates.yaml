# Fig. 8 variant (not in the paper): the slalom with every post 0.1 m farther from the line,
# at (-1, -0.6), (0, 0.6), (1, -0.6), (2, 0.6) m; everything else as fig8_slalom.yaml.
#
# Why: on the paper's course consecutive posts are 1.414 m apart, and a base circle that keeps
# d_s = 0.1 m from both needs 2 (r_o + r_b + d_s) = 1.4 m, a 14 mm corridor; the 0.01 m sensing
# margin of our lidar closes it, and without the margin the Ridgeback's chassis (corners 0.62 m
# from the centre, beyond r_b + d_s = 0.6 m) touches the posts and sticks. Here the corridor is
# 0.15 m wide, and the run shows what the controller does on a passable course of the same
# shape: the tracking error to set beside the paper's 4.22 cm.
description: "Fig. 8 variant: the slalom with the posts at |y| = 0.6 m (passable gates)"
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
