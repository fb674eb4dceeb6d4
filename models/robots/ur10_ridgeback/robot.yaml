# UR10 (CB3) on a Clearpath Ridgeback with a Robotiq FT 300 and the foam-tipped tool: the
# paper's robot and the default. The testbed loads its curated MJCF (every paper result stays
# as it was); `mmsim robot check` and the tests check the generated one against it. Sources of
# every number: docs/sources.md §0-§3 and §7.
name: ur10_ridgeback
doc: UR10 (CB3, 6 DOF) on a Clearpath Ridgeback (omnidirectional), FT 300 at the wrist
curated_mjcf: ../../ur10_ridgeback.xml
base:
  type: omni
  # The Ridgeback's 960 x 793 mm outline (datasheet).
  footprint: [[0.48, 0.3965], [-0.48, 0.3965], [-0.48, -0.3965], [0.48, -0.3965]]
  size_m: [0.96, 0.793, 0.288]      # datasheet 960 x 793 mm; 0.288 m from the clearance to the deck
  clearance_m: 0.018                # datasheet
  mass_kg: 135.0                    # datasheet (its URDF totals 195 kg)
  com_m: [0.012, 0.002, 0.162]      # ridgeback.urdf.xacro chassis CoM x, y; z: the box centre
  inertia_kg_m2: [8.0, 11.3, 17.4]  # models/ur10_ridgeback.urdf
  riser_radius_m: 0.08
  velocity_limit: [1.1, 1.1, 2.0]       # ridgeback_control control.yaml
  acceleration_limit: [1.0, 1.0, 1.0]   # the paper's kinematics.h (the simulated lag)
  effort_limit: 1000.0                  # models/ur10_ridgeback.urdf's base joints
arm:
  urdf: ../../ur10_ridgeback.urdf
  base_link: ur10_base_link
  mount_xyz_m: [0.27, 0.01, 0.653]  # the paper's kinematics.h: UR DH Base in the base frame
  mount_rpy_rad: [0, 0, 0]
  acceleration_limit: [8.0]         # the paper's kinematics.h, every arm joint
tool:
  ee_frame: tool_tip
  foam_link: foam
  foam_stiffness_N_m: 3000.0  # FACTS section 0: no source, ~40 N per 13 mm
  foam_damping_N_s_m: 5.0
  foam_armature_kg: 0.03
  foam_range_m: [-0.03, 0.01]
ft_sensor:
  frame: ft_sensor
  body: ft300_link
lidar:
  frame: lidar
  xyz_m: [0.3932, 0, 0.259]  # hokuyo_ust-10lx_mount.urdf.xacro, above the floor
  yaw_rad: 0.0
  fov_deg: 270.0             # UST-10LX datasheet
  range_m: [0.06, 10.0]
# mm_diff_ik mm_control/config/home.yaml (DH joint angles, rad).
homes:
  - {name: standard, q: [0.0, -2.3562, -1.5708, -2.3562, -1.5708, 1.5708]}
  - {name: push, q: [0.0, -2.70526, -1.5708, -2.007128, -1.5708, 1.5708]}
  - {name: push_low, q: [0.0, -2.9671, -1.5708, -1.7453, -1.5708, 1.5708]}
