# Table I (Section IV-B): Spiral, full-pose tracking. Q = 100 I6, Kp = I6, R = I9, 30 s.
description: "Table I: Spiral, full pose"
controller:
  Q: 100
task:
  trajectory: {type: spiral}
