# An example that states more than it needs to: every key here is optional, and an absent key
# keeps the paper's value. The Figure 8 of Table I, full pose, with the second (hierarchical)
# QP (12) raising the arm's manipulability. Run it with
#   build/mmsim run scenarios/examples/figure8_manipulability.yaml
# and compare mean_manipulability in the summary with the plain run (--set
# controller.manipulability.mode=off).
name: figure8_manipulability
description: "Figure 8, full pose, Constraint-form manipulability maximisation (w = 10)"
duration_s: 30
seed: 1
robot:
  base: [0.0, 0.0, 0.0]      # x (m), y (m), yaw (rad)
  arm: standard              # standard | push | push_low | six joint angles (rad)
controller:
  Q: [100, 100, 100, 100, 100, 100]
  R: 1
  Kp: [1, 1, 1, 1, 1, 1]
  bounds: {base: [0.5, 0.5, 0.25], arm_radps: [0.25, 0.25, 0.25, 0.25, 0.25, 0.25]}
  manipulability: {mode: constraint, weight: 10}
task:
  mode: pose
  trajectory: {type: figure8, duration_s: 30, figure8: {radius_m: 0.25}}
sim:
  timestep_s: 0.002
  latency_ticks: 1
noise:
  enabled: true
outputs: {timeseries: true, metrics: true}
