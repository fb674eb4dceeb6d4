# Fig. 8 (Section IV-E): the slalom. Four posts of radius 0.1 m at (-1, -0.5), (0, 0.5),
# (1, -0.5), (2, 0.5) m (docs/sources.md §5, obstacle_detection_sim.py); the base starts at (-2, 0, 0)
# with the `standard` arm; the EE follows a 4 m line in +x in 15 s (quintic time scaling, peak
# 0.5 m/s) with Q = 10 diag(1,1,1,0,0,0), Kp = I6. Velocity dampers (8): d_i = 1 m,
# d_s = 0.1 m, xi = 1 m/s, r_b = 0.5 m (the defaults). The obstacles come from the simulated
# UST-10LX (40 Hz, seeded noise) through the cluster extraction; the clearance metrics are the
# sim's ground truth. 2 s after the line ends let the EE settle on its end point.
#
# lidar.inflation_m = 0.01 m is added to every extracted radius: under the 0.03 m range noise
# the cluster fits err by up to ~8 mm, and without a margin the base, pressed against a post's
# damper, came 8 mm inside d_s (ground truth). With it the course is not passable: consecutive
# posts are 1.414 m apart and a base circle d_s from both needs 1.4 m (a 14 mm corridor, less
# than twice the margin), so the base stops safely at the first gate. Without the margin it
# squeezes in, but the chassis corners (0.62 m from the centre > r_b + d_s) touch the posts
# and it sticks at the second gate. See fig8_slalom_wide_gates.yaml for a passable course.
description: "Fig. 8: slalom with the EE on a 4 m line"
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
    - {position_m: [-1, -0.5], radius_m: 0.1, height_m: 1}
    - {position_m: [0, 0.5], radius_m: 0.1, height_m: 1}
    - {position_m: [1, -0.5], radius_m: 0.1, height_m: 1}
    - {position_m: [2, 0.5], radius_m: 0.1, height_m: 1}
lidar: {method: clusters, inflation_m: 0.01}
