# Arm and tool collision avoidance (ours, not in the paper): the EE follows a 2 m
# line in +x at the standard arm's height, and a tall post (2 m, r 0.1 m) stands 0.22 m beside
# the line, on the side of the arm's plane. The base circle passes it with room to spare until
# the base nears it, but the forearm, which runs 0.12 m to the left of the tool, reaches the post
# first: without the arm's dampers it hits (contacts_with_obstacles > 0, min_arm_clearance_m
# < 0); with them (controller.arm_avoidance.enabled, below) the arm and base shift away and pass
# it clear. Run the circle-only controller with --set controller.arm_avoidance.enabled=false.
#
# The post comes from the lidar, as in Fig. 8, and the arm's dampers take it as infinitely tall
# (mm/control/arm_collision.h). The clearance and contact metrics are MuJoCo's ground truth.
description: "Arm avoidance: the EE line passes a tall post that the forearm would hit"
duration_s: 12
robot:
  base: [0, 0, 0]
  arm: standard
controller:
  Q: [10, 10, 10, 0, 0, 0]
  Kp: 1
  obstacles: {enabled: true, influence_m: 1, safety_m: 0.1, xi_mps: 1, base_radius_m: 0.5}
  arm_avoidance: {enabled: true, influence_m: 0.3, safety_m: 0.05, xi_mps: 0.5}
task:
  trajectory: {type: line, duration_s: 10, line: {offset_m: [2, 0, 0], segments: 1}}
environment:
  obstacles:
    - {position_m: [2.0, 0.066], radius_m: 0.1, height_m: 2}
lidar: {method: clusters, inflation_m: 0.01}
