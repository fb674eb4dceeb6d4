# Table II (Section IV-C): Figure 8 with the arm only (the base's velocity bounds are zero),
# position-only tracking as in Table I.
description: "Table II: Figure 8, arm only"
controller:
  Q: [100, 100, 100, 0, 0, 0]
  bounds: {base: [0, 0, 0]}
task:
  trajectory: {type: figure8}
