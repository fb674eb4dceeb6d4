# Fault scenario: the wide-gates slalom with the lidar's left front sector (0 to 90 deg)
# blind for 4 s.
# Everything else as scenarios/paper/fig8_slalom_wide_gates.yaml.
description: "Lidar occlusion of the sector [0, 1.571] rad, t = 5 to 9 s, on the wide-gates slalom: posts on the left vanish from the scan"
duration_s: 17
robot:
  base: [-2, 0, 0]
  arm: standard
controller:
  Q: [10, 10, 10, 0, 0, 0]
  Kp: 1
  obstacles: {enabled: true, influence_m: 1, safety_m: 0.1, xi_mps: 1, base_radius_m: 0.5}
task:
  trajectory: {type: line, duration_s: 15, line: {offset_m: [4, 0, 0], segments: 1}}
environment:
  obstacles:
    - {position_m: [-1, -0.6], radius_m: 0.1, height_m: 1}
    - {position_m: [0, 0.6], radius_m: 0.1, height_m: 1}
    - {position_m: [1, -0.6], radius_m: 0.1, height_m: 1}
    - {position_m: [2, 0.6], radius_m: 0.1, height_m: 1}
lidar: {method: clusters, inflation_m: 0.01}
faults:
  - {type: lidar_occlusion, t_s: 5, duration_s: 4, sector_rad: [0, 1.571]}
