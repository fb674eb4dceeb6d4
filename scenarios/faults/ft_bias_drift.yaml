# Fault scenario: Fig. 11 pushing with a force bias growing at 2 N/s against the push (x)
# for 6 s.
# Everything else as scenarios/paper/fig11_pushing.yaml.
description: "FT bias drift of 2 N/s along -x (12 N at the end), t = 12 to 18 s, on Fig. 11 pushing: the contact estimate drifts"
duration_s: 35
robot:
  base: [-3.5, 0.154, 0]
  arm: push
task:
  mode: push
  trajectory: {type: point}
controller:
  push: {speed_mps: 0.2, alpha_push: -0.5, alpha_f_per_tick: 0.01, f_threshold_N: 5, goal_m: [3, 0]}
environment:
  barrel: {enabled: true, position_m: [-1.721, 0], radius_m: 0.28, height_m: 0.85, mass_kg: 8,
           friction: 0.4, contact_friction: 0.4}
  perturbation: {enabled: true, time_s: 8, duration_s: 0.5, force_N: [0, 30, 0]}
faults:
  - {type: ft_bias_drift, t_s: 12, duration_s: 6, drift_N_per_s: [-2, 0, 0]}
