# Table I (Section IV-B): Figure 8, full-pose tracking. Q = 100 I6, Kp = I6, R = I9, 30 s.
description: "Table I: Figure 8, full pose"
controller:
  Q: 100
task:
  trajectory: {type: figure8}
