# Table I (Section IV-B): Ellipse, full-pose tracking. Q = 100 I6, Kp = I6, R = I9, 30 s.
description: "Table I: Ellipse, full pose"
controller:
  Q: 100
task:
  trajectory: {type: ellipse}
