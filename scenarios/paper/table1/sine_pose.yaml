# Table I (Section IV-B): Sine, full-pose tracking. Q = 100 I6, Kp = I6, R = I9, 30 s.
description: "Table I: Sine, full pose"
controller:
  Q: 100
task:
  trajectory: {type: sine}
# Free motion: a 4 ms physics step (2 per tick), as accurate here as 2 ms (every metric
# within 0.33 % of it, nearer than 1 ms is: tests/scenario/experiment/timestep_test.cc). The scenarios
# with contact keep 2 ms for the foam's spring.
sim: {timestep_s: 0.004}
