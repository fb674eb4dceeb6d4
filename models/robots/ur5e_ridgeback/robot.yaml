# UR5e (6 DOF, a smaller arm) on the Ridgeback, mounted where the paper mounts the UR10, with the
# FT 300 and the foam-tipped tool. Sources: docs/sources.md §7.
name: ur5e_ridgeback
doc: UR5e (e-Series, 6 DOF) on a Clearpath Ridgeback (omnidirectional), FT 300 at the wrist
base:
  type: omni
  footprint: [[0.48, 0.3965], [-0.48, 0.3965], [-0.48, -0.3965], [0.48, -0.3965]]
  size_m: [0.96, 0.793, 0.288]
  clearance_m: 0.018
  mass_kg: 135.0
  com_m: [0.012, 0.002, 0.162]
  inertia_kg_m2: [8.0, 11.3, 17.4]
  riser_radius_m: 0.08
  velocity_limit: [1.1, 1.1, 2.0]
  acceleration_limit: [1.0, 1.0, 1.0]
  effort_limit: 1000.0
arm:
  urdf: ur5e_ridgeback.urdf
  base_link: ur5e_base_link
  mount_xyz_m: [0.27, 0.01, 0.653]  # the UR10's mount (ours: the same riser)
  mount_rpy_rad: [0, 0, 0]
  acceleration_limit: [8.0]         # as the UR10 (UR publishes none)
tool:
  ee_frame: tool_tip
  foam_link: foam
  foam_stiffness_N_m: 3000.0
  foam_damping_N_s_m: 5.0
  foam_armature_kg: 0.03
  foam_range_m: [-0.03, 0.01]
ft_sensor:
  frame: ft_sensor
  body: ft300_link
lidar:
  frame: lidar
  xyz_m: [0.3932, 0, 0.259]
  yaw_rad: 0.0
  fov_deg: 270.0
  range_m: [0.06, 10.0]
# The UR10's homes: the same joint conventions put the tool forward, about 0.3 m closer.
homes:
  - {name: standard, q: [0.0, -2.3562, -1.5708, -2.3562, -1.5708, 1.5708]}
  - {name: push, q: [0.0, -2.70526, -1.5708, -2.007128, -1.5708, 1.5708]}
  - {name: push_low, q: [0.0, -2.9671, -1.5708, -1.7453, -1.5708, 1.5708]}
