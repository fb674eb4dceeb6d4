# Fault scenario: Table I Figure 8 (full pose) with the reported base pose off by 0.2 m
# in x and 0.1 rad for 1 s.
# Everything else as scenarios/paper/table1/figure8_pose.yaml.
description: "Mocap jump of (0.2 m, 0, 0.1 rad), t = 12 to 13 s, on the Table I Figure 8: an impossible jump must be refused, not followed"
controller:
  Q: 100
task:
  trajectory: {type: figure8}
faults:
  - {type: mocap_jump, t_s: 12, duration_s: 1, offset: [0.2, 0, 0.1]}
