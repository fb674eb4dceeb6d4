# A post crossing the robot's path: the Fig. 8 line (4 m in +x in 15 s from (-2, 0, 0)), and a
# post of radius 0.1 m that waits at (0.6, 2) m, then crosses the line at 0.5 m/s from t = 3.5 s
# to t = 11.5 s, on a path (environment.obstacles[i].path). It crosses y = 0 at t = 7.5 s, when
# the base would be at x = 0 (the line's middle), 0.6 m from it: the base must yield. It is
# 0.45 m tall, below the arm (see head_on.yaml): the EE's line crosses the post's path, and
# a taller post would meet the forearm, which no damper guards yet.
#
# With lidar.track_velocity the dampers (8) bound the approach speed relative to the post's
# estimated velocity; safety_m = 0.15 m covers the chassis corners (0.62 m from the centre,
# see slalom_dynamic.yaml).
description: "A post crossing the Fig. 8 line at 0.5 m/s in front of the robot"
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
    - radius_m: 0.1
      height_m: 0.45
      path:
        - {t_s: 3.5, position_m: [0.6, 2]}
        - {t_s: 11.5, position_m: [0.6, -2]}
lidar: {method: clusters, inflation_m: 0.01, track_velocity: true}
