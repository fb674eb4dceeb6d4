# UR5e on a Clearpath Husky A200: a differential-drive (skid-steer) base that cannot move
# sideways; the arm sits on the top plate. Sources: docs/sources.md §7.
name: ur5e_husky
doc: UR5e (e-Series, 6 DOF) on a Clearpath Husky A200 (differential drive), FT 300 at the wrist
base:
  type: diff_drive
  # The Husky's 990 x 670 mm outline (user manual).
  footprint: [[0.495, 0.335], [-0.495, 0.335], [-0.495, -0.335], [0.495, -0.335]]
  size_m: [0.99, 0.67, 0.247]   # manual outline; from the 0.13 m clearance to the top plate at 0.377 m
  clearance_m: 0.13             # user manual
  mass_kg: 50.0                 # user manual (its URDF totals 56.6 kg)
  com_m: [0, 0, 0.2535]         # ours: the box centre
  inertia_kg_m2: [2.1246208333333336, 4.337954166666667, 5.954166666666667]  # a solid box of 50 kg
  riser_radius_m: 0.0
  velocity_limit: [1.0, 2.0]      # husky_control control.yaml: v, wz
  acceleration_limit: [3.0, 6.0]  # husky_control control.yaml
  effort_limit: 1000.0            # as the Ridgeback's servo
  track_m: 0.555                  # user manual's effective track
arm:
  urdf: ur5e_husky.urdf
  base_link: ur5e_base_link
  mount_xyz_m: [0.0812, 0, 0.377]  # husky decorations.urdf.xacro: the top plate's centre
  mount_rpy_rad: [0, 0, 0]
  acceleration_limit: [8.0]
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
  xyz_m: [0.4, 0, 0.412]  # ours: a UST-10LX on the top plate's front edge (the Husky ships none)
  yaw_rad: 0.0
  fov_deg: 270.0
  range_m: [0.06, 10.0]
homes:
  - {name: standard, q: [0.0, -2.3562, -1.5708, -2.3562, -1.5708, 1.5708]}
  - {name: push, q: [0.0, -2.70526, -1.5708, -2.007128, -1.5708, 1.5708]}
  - {name: push_low, q: [0.0, -2.9671, -1.5708, -1.7453, -1.5708, 1.5708]}
