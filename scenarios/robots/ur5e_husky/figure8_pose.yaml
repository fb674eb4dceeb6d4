# Table I (Section IV-B), Figure 8, full pose, on the UR5e on a Husky-class differential-drive
# base: the paper's file (scenarios/paper/table1/figure8_pose.yaml) with robot.model set. Q =
# 100, Kp = I6, R = I, 30 s. The base cannot move sideways: the arm takes the sideways part of
# the path while the base turns (controller.R and bounds: the vy entry is unused).
description: "Table I on ur5e_husky: Figure 8, full pose"
robot: {model: ur5e_husky, base: [0, 0, 0], arm: standard}
controller:
  Q: 100
task:
  trajectory: {type: figure8}
# Free motion: a 4 ms physics step, as the paper's Table I files (scenarios/paper/table1/).
sim: {timestep_s: 0.004}
