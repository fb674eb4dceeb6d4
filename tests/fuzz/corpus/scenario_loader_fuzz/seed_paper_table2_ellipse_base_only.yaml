# Table II (Section IV-C): Ellipse with the base only (the arm's velocity bounds are zero),
# position-only tracking as in Table I.
description: "Table II: Ellipse, base only"
controller:
  Q: [100, 100, 100, 0, 0, 0]
  bounds: {arm_radps: [0, 0, 0, 0, 0, 0]}
task:
  trajectory: {type: ellipse}
