# Table I (Section IV-B): Sine, full-pose tracking. Q = 100 I6, Kp = I6, R = I9, 30 s.
description: "Table I: Sine, full pose"
controller:
  Q: 100
task:
  trajectory: {type: sine}
