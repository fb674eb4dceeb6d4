# Table I (Section IV-B), Line, full pose, on the UR5e on a Husky-class differential-drive
# base: the paper's file (scenarios/paper/table1/line_pose.yaml) with robot.model set. Q =
# 100, Kp = I6, R = I, 30 s. The base cannot move sideways: the arm takes the sideways part of
# the path while the base turns (controller.R and bounds: the vy entry is unused).
description: "Table I on ur5e_husky: Line, full pose"
robot: {model: ur5e_husky, base: [0, 0, 0], arm: standard}
controller:
  Q: 100
task:
  trajectory: {type: line}
# Free motion: a 4 ms physics step, as the paper's Table I files (scenarios/paper/table1/).
sim: {timestep_s: 0.004}
