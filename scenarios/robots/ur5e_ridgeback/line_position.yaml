# Table I (Section IV-B), Line, position only, on the UR5e (6 DOF, a smaller arm) on the
# Ridgeback: the paper's file (scenarios/paper/table1/line_position.yaml) with robot.model
# set. Q = [100, 100, 100, 0, 0, 0], Kp = I6, R = I, 30 s.
description: "Table I on ur5e_ridgeback: Line, position only"
robot: {model: ur5e_ridgeback, base: [0, 0, 0], arm: standard}
controller:
  Q: [100, 100, 100, 0, 0, 0]
task:
  trajectory: {type: line}
# Free motion: a 4 ms physics step, as the paper's Table I files (scenarios/paper/table1/).
sim: {timestep_s: 0.004}
