# The paper's slalom (Fig. 8, ../paper/fig8_slalom.yaml: posts at (-1, -0.5), (0, 0.5),
# (1, -0.5), (2, 0.5) m, r 0.1 m) with the lidar and its noise, and the dampers (8) acting on
# the chassis box itself (0.96 x 0.793 m, docs/sources.md §2) instead of the paper's circle
# of r_b = 0.5 m.
#
# The circle leaves a 14 mm corridor between consecutive posts and the base stops at the
# first gate. The chassis is 0.793 m wide, and a gate has 1.214 m of free space: it fits with
# d_s = 0.1 m on both sides if the base turns to cross the gate lengthwise. The box's row
# couples the yaw through its closest point, but the QP, which only looks one tick ahead,
# turns the wrong way at the first gate: the second post meets the flat front face near its
# left corner, and turning left is what lets the face advance. The base then wedges between
# the posts, safely, and stops (see fig8_slalom_circles.yaml, whose rounded ends see the
# post to the side and turn the base the right way). The clearance that matters is
# min_chassis_clearance_m, the sim's true box.
description: "Fig. 8 slalom, the chassis as a box"
duration_s: 17
robot:
  base: [-2, 0, 0]
  arm: standard
controller:
  Q: [10, 10, 10, 0, 0, 0]
  Kp: 1
  obstacles:
    enabled: true
    influence_m: 1
    safety_m: 0.1
    xi_mps: 1
    footprint: box
    box_size_m: [0.96, 0.793]
task:
  trajectory: {type: line, duration_s: 15, line: {offset_m: [4, 0, 0], segments: 1}}
environment:
  obstacles:
    - {position_m: [-1, -0.5], radius_m: 0.1, height_m: 1}
    - {position_m: [0, 0.5], radius_m: 0.1, height_m: 1}
    - {position_m: [1, -0.5], radius_m: 0.1, height_m: 1}
    - {position_m: [2, 0.5], radius_m: 0.1, height_m: 1}
lidar: {method: clusters, inflation_m: 0.01, noise: true}
