# Fault scenario: Table I Figure 8 (full pose) with the motion-capture base pose frozen
# for 2 s.
# Everything else as scenarios/paper/table1/figure8_pose.yaml.
description: "Mocap dropout, t = 12 to 14 s, on the Table I Figure 8: the stale base pose must bring the robot to a safe stop"
controller:
  Q: 100
task:
  trajectory: {type: figure8}
faults:
  - {type: mocap_dropout, t_s: 12, duration_s: 2}
