# Table II (Section IV-C): Ellipse with the arm only (the base's velocity bounds are zero),
# position-only tracking as in Table I.
description: "Table II: Ellipse, arm only"
controller:
  Q: [100, 100, 100, 0, 0, 0]
  bounds: {base: [0, 0, 0]}
task:
  trajectory: {type: ellipse}
