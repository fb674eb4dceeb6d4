# Fault scenario: Table I Figure 8 (full pose) with half the commands lost for 4 s.
# Everything else as scenarios/paper/table1/figure8_pose.yaml.
description: "Command drop with probability 0.5, t = 12 to 16 s, on the Table I Figure 8: the servo holds the previous command"
controller:
  Q: 100
task:
  trajectory: {type: figure8}
faults:
  - {type: command_drop, t_s: 12, duration_s: 4, probability: 0.5}
