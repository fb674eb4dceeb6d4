# Table I (Section IV-B): Ellipse, position-only tracking. Q = 100 diag(1,1,1,0,0,0),
# Kp = I6, R = I9, 30 s; everything else is the paper's default.
description: "Table I: Ellipse, position only"
controller:
  Q: [100, 100, 100, 0, 0, 0]
task:
  trajectory: {type: ellipse}
# Free motion: a 4 ms physics step (2 per tick), as accurate here as 2 ms (every metric
# within 0.33 % of it, nearer than 1 ms is: tests/scenario/experiment/timestep_test.cc). The scenarios
# with contact keep 2 ms for the foam's spring.
sim: {timestep_s: 0.004}
