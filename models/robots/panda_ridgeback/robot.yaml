# Franka Emika Panda (7 DOF: redundant) on the Ridgeback, mounted where the paper mounts the
# UR10, with the foam-tipped tool on its flange and no FT sensor. Sources: docs/sources.md §7.
name: panda_ridgeback
doc: Franka Emika Panda (7 DOF) on a Clearpath Ridgeback (omnidirectional), no FT sensor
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
  urdf: panda_ridgeback.urdf
  base_link: panda_link0
  mount_xyz_m: [0.27, 0.01, 0.653]  # the UR10's mount (ours: the same riser)
  mount_rpy_rad: [0, 0, 0]
  # Franka's joint acceleration limits (Panda, libfranka < 0.10), rad/s^2.
  acceleration_limit: [15.0, 7.5, 10.0, 12.5, 15.0, 20.0, 20.0]
tool:
  ee_frame: tool_tip
  foam_link: foam
  foam_stiffness_N_m: 3000.0
  foam_damping_N_s_m: 5.0
  foam_armature_kg: 0.03
  foam_range_m: [-0.03, 0.01]
lidar:
  frame: lidar
  xyz_m: [0.3932, 0, 0.259]
  yaw_rad: 0.0
  fov_deg: 270.0
  range_m: [0.06, 10.0]
homes:
  # Franka's "ready" pose: the flange points down, 0.307 m ahead of and 0.590 m above link0.
  - {name: ready, q: [0.0, -0.7853981633974483, 0.0, -2.356194490192345, 0.0, 1.5707963267948966, 0.7853981633974483]}
  # Ours: the tool axis forward (+x of the base), as the UR10's standard; q6 = pi/2 + q2 - q4.
  - {name: standard, q: [0.0, 0.5, 0.0, -1.4, 0.0, 3.4707963267948966, 0.7853981633974483]}
