# Fault scenario: Fig. 6 force regulation with 100 N one-sample spikes on the FT reading
# every 0.5 s during the 20 N step.
# Everything else as scenarios/paper/fig6_force_regulation.yaml.
description: "FT spikes of 100 N (pressing), one sample every 0.5 s, t = 18 to 22 s, on Fig. 6: spikes must be rejected, the true force stay near 20 N"
duration_s: 40
robot:
  base: [0, 0, 0]
  arm: [0, -2.3, -1.3, -4.253982, -1.5708, 1.5708]
controller:
  Q: 1
  Kp: [1, 1, 0, 1, 1, 1]
  Kf: [0, 0, 0.005, 0, 0, 0]
task:
  mode: admittance
  trajectory: {type: point}
  wrench_schedule:
    - {t_s: 0, wrench: [0, 0, -5, 0, 0, 0]}
    - {t_s: 8, wrench: [0, 0, -10, 0, 0, 0]}
    - {t_s: 16, wrench: [0, 0, -20, 0, 0, 0]}
    - {t_s: 24, wrench: [0, 0, -30, 0, 0, 0]}
    - {t_s: 32, wrench: [0, 0, -40, 0, 0, 0]}
environment:
  table: {enabled: true, center_m: [1.1, 0.15], size_m: [0.8, 1.2], height_m: 0.59, friction: 0.3}
faults:
  - {type: ft_spike, t_s: 18, duration_s: 4, force_N: [0, 0, -100], spike_every_s: 0.5}
