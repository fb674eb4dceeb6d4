# Table II (Section IV-C): Sine with the base only (the arm's velocity bounds are zero),
# position-only tracking as in Table I.
description: "Table II: Sine, base only"
controller:
  Q: [100, 100, 100, 0, 0, 0]
  bounds: {arm_radps: [0, 0, 0, 0, 0, 0]}
task:
  trajectory: {type: sine}
# Free motion: a 4 ms physics step (2 per tick), as accurate here as 2 ms (every metric
# within 0.33 % of it, nearer than 1 ms is: tests/scenario/experiment/timestep_test.cc). The scenarios
# with contact keep 2 ms for the foam's spring.
sim: {timestep_s: 0.004}
