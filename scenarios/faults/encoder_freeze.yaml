# Fault scenario: Table I Figure 8 (full pose) with the elbow encoder (joint 3) frozen
# for 2 s.
# Everything else as scenarios/paper/table1/figure8_pose.yaml.
description: "Encoder freeze of arm joint 3 (elbow), t = 12 to 14 s, on the Table I Figure 8: a joint that reads still while commanded must stop the robot"
controller:
  Q: 100
task:
  trajectory: {type: figure8}
faults:
  - {type: encoder_freeze, t_s: 12, duration_s: 2, joint: 3}
