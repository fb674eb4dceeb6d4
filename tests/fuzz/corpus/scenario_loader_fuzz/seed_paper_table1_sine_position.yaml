# Table I (Section IV-B): Sine, position-only tracking. Q = 100 diag(1,1,1,0,0,0),
# Kp = I6, R = I9, 30 s; everything else is the paper's default.
description: "Table I: Sine, position only"
controller:
  Q: [100, 100, 100, 0, 0, 0]
task:
  trajectory: {type: sine}
