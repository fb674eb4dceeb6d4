<?xml version="1.0"?>
<!--
  UR10 (CB3) on a Clearpath Ridgeback, with a Robotiq FT 300 and a foam-tipped tool.
  Written for mmsim from the numbers in docs/sources.md, which gives the source of each:
  - UR10 joint origins: ros-industrial universal_robot noetic layout (ur_macro.xacro) with the
    DH parameters of config/ur10/physical_parameters.yaml: d1 = 0.1273, a2 = -0.612,
    a3 = -0.5723, d4 = 0.163941, d5 = 0.1157, d6 = 0.0922 m. Joint angles equal DH angles.
  - UR10 link inertias: noetic ur_macro.xacro (solid cylinders, ixx = iyy = m(3r^2+L^2)/12).
  - UR10 limits: noetic joint_limits.yaml (velocity) and the datasheet (effort, +-360 deg;
    elbow +-pi as in the noetic URDF). The controller's tighter limits live in its config.
  - Arm mount: the paper's kinematics (mm_diff_ik kinematics.h): the UR DH "Base" frame sits at
    (0.27, 0.01, 0.653) m in the base frame, no rotation. The base frame is on the floor under
    the Ridgeback centre, yawed with the base.
  - Ridgeback: 960 x 793 x 296 mm, 135 kg (datasheet), 18 mm ground clearance.
  - Tool: FT 300 body 0.3 kg, r 0.0375, h 0.0375 (datasheet); FT frame 0.02 m and the foam
    tip (the controlled point) 0.29 m past the flange along the tool axis (mm_diff_ik d7).
  The planar base is three joints: prismatic x, prismatic y (world axes), revolute yaw.
  Shapes are simple primitives (no meshes). Frames named like the noetic URDF.
-->
<robot name="ur10_ridgeback">
  <material name="ridgeback_yellow"><color rgba="0.95 0.75 0.1 1"/></material>
  <material name="ur_grey"><color rgba="0.7 0.72 0.75 1"/></material>
  <material name="ur_blue"><color rgba="0.2 0.45 0.8 1"/></material>
  <material name="black"><color rgba="0.1 0.1 0.1 1"/></material>
  <material name="foam"><color rgba="0.9 0.3 0.2 1"/></material>

  <link name="world"/>

  <!-- Planar base: x, y along the world axes, then yaw. Massless intermediate links. -->
  <joint name="base_x_joint" type="prismatic">
    <parent link="world"/><child link="base_x_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <limit lower="-1000" upper="1000" velocity="1.1" effort="1000"/>
  </joint>
  <link name="base_x_link"/>
  <joint name="base_y_joint" type="prismatic">
    <parent link="base_x_link"/><child link="base_y_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-1000" upper="1000" velocity="1.1" effort="1000"/>
  </joint>
  <link name="base_y_link"/>
  <joint name="base_yaw_joint" type="continuous">
    <parent link="base_y_link"/><child link="base_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit velocity="2.0" effort="1000"/>
  </joint>

  <!-- base_link: on the floor under the Ridgeback centre. Chassis from 0.018 m to 0.306 m. -->
  <link name="base_link">
    <inertial>
      <origin xyz="0.012 0.002 0.162"/>
      <mass value="135.0"/>
      <inertia ixx="8.0" ixy="0" ixz="0" iyy="11.3" iyz="0" izz="17.4"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.162"/>
      <geometry><box size="0.96 0.793 0.288"/></geometry>
      <material name="ridgeback_yellow"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.162"/>
      <geometry><box size="0.96 0.793 0.288"/></geometry>
    </collision>
    <!-- Riser from the deck (0.306 m) to the arm mount (0.653 m). -->
    <visual>
      <origin xyz="0.27 0.01 0.4795"/>
      <geometry><cylinder radius="0.08" length="0.347"/></geometry>
      <material name="black"/>
    </visual>
  </link>

  <!-- Front laser (Hokuyo UST-10LX): ridgeback hokuyo_ust-10lx_mount, 0.3932 m ahead of the
       chassis centre, 0.233 m above chassis_link, which is 0.026 m above the floor. -->
  <joint name="laser_joint" type="fixed">
    <parent link="base_link"/><child link="laser"/>
    <origin xyz="0.3932 0 0.259" rpy="0 0 0"/>
  </joint>
  <link name="laser">
    <inertial><mass value="0.13"/><inertia ixx="8e-5" ixy="0" ixz="0" iyy="8e-5" iyz="0" izz="5e-5"/></inertial>
    <visual><geometry><box size="0.05 0.05 0.07"/></geometry><material name="black"/></visual>
  </link>

  <!-- The UR DH "Base" frame (= noetic base_link_inertia orientation). -->
  <joint name="arm_mount_joint" type="fixed">
    <parent link="base_link"/><child link="ur10_base_link"/>
    <origin xyz="0.27 0.01 0.653" rpy="0 0 0"/>
  </joint>
  <link name="ur10_base_link">
    <inertial><mass value="4.0"/><inertia ixx="0.00611" ixy="0" ixz="0" iyy="0.00611" iyz="0" izz="0.01125"/></inertial>
    <visual><origin xyz="0 0 0.019"/><geometry><cylinder radius="0.075" length="0.038"/></geometry><material name="ur_grey"/></visual>
  </link>

  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="ur10_base_link"/><child link="shoulder_link"/>
    <origin xyz="0 0 0.1273" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="2.094" effort="330"/>
  </joint>
  <link name="shoulder_link">
    <inertial><mass value="7.778"/><inertia ixx="0.03147" ixy="0" ixz="0" iyy="0.03147" iyz="0" izz="0.02188"/></inertial>
    <visual><geometry><cylinder radius="0.075" length="0.178"/></geometry><material name="ur_blue"/></visual>
    <collision><geometry><cylinder radius="0.075" length="0.178"/></geometry></collision>
  </link>

  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="shoulder_link"/><child link="upper_arm_link"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="2.094" effort="330"/>
  </joint>
  <link name="upper_arm_link">
    <inertial>
      <origin xyz="-0.306 0 0.175" rpy="0 1.5707963267948966 0"/>
      <mass value="12.93"/>
      <inertia ixx="0.42175" ixy="0" ixz="0" iyy="0.42175" iyz="0" izz="0.03637"/>
    </inertial>
    <visual>
      <origin xyz="-0.306 0 0.175" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.06" length="0.612"/></geometry><material name="ur_grey"/>
    </visual>
    <collision>
      <origin xyz="-0.306 0 0.175" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.06" length="0.612"/></geometry>
    </collision>
  </link>

  <joint name="elbow_joint" type="revolute">
    <parent link="upper_arm_link"/><child link="forearm_link"/>
    <origin xyz="-0.612 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" velocity="3.1416" effort="150"/>
  </joint>
  <link name="forearm_link">
    <inertial>
      <origin xyz="-0.28615 0 0.049042" rpy="0 1.5707963267948966 0"/>
      <mass value="3.87"/>
      <inertia ixx="0.11107" ixy="0" ixz="0" iyy="0.11107" iyz="0" izz="0.01088"/>
    </inertial>
    <visual>
      <origin xyz="-0.28615 0 0.049042" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.05" length="0.5723"/></geometry><material name="ur_grey"/>
    </visual>
    <collision>
      <origin xyz="-0.28615 0 0.049042" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.05" length="0.5723"/></geometry>
    </collision>
  </link>

  <joint name="wrist_1_joint" type="revolute">
    <parent link="forearm_link"/><child link="wrist_1_link"/>
    <origin xyz="-0.5723 0 0.163941" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.1416" effort="56"/>
  </joint>
  <link name="wrist_1_link">
    <inertial><mass value="1.96"/><inertia ixx="0.00511" ixy="0" ixz="0" iyy="0.00511" iyz="0" izz="0.00551"/></inertial>
    <visual><geometry><cylinder radius="0.045" length="0.12"/></geometry><material name="ur_blue"/></visual>
  </link>

  <joint name="wrist_2_joint" type="revolute">
    <parent link="wrist_1_link"/><child link="wrist_2_link"/>
    <origin xyz="0 -0.1157 0" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.1416" effort="56"/>
  </joint>
  <link name="wrist_2_link">
    <inertial><mass value="1.96"/><inertia ixx="0.00408" ixy="0" ixz="0" iyy="0.00408" iyz="0" izz="0.00551"/></inertial>
    <visual><geometry><cylinder radius="0.045" length="0.09"/></geometry><material name="ur_blue"/></visual>
  </link>

  <joint name="wrist_3_joint" type="revolute">
    <parent link="wrist_3_link"/><child link="wrist_3_link"/>
    <origin xyz="0 0.0922 0" rpy="1.5707963267948966 3.141592653589793 3.141592653589793"/><axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.1416" effort="56"/>
  </joint>
  <link name="wrist_3_link">
    <inertial><origin xyz="0 0 -0.01525"/><mass value="0.202"/><inertia ixx="0.00012" ixy="0" ixz="0" iyy="0.00012" iyz="0" izz="0.00020"/></inertial>
    <visual><origin xyz="0 0 -0.01525"/><geometry><cylinder radius="0.045" length="0.0305"/></geometry><material name="ur_grey"/></visual>
  </link>

  <joint name="flange_joint" type="fixed">
    <parent link="wrist_3_link"/><child link="flange"/>
    <origin xyz="0 0 0" rpy="0 -1.5707963267948966 -1.5707963267948966"/>
  </joint>
  <link name="flange"/>
  <!-- tool0: z out of the flange (the tool axis). -->
  <joint name="tool0_joint" type="fixed">
    <parent link="flange"/><child link="tool0"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 1.5707963267948966"/>
  </joint>
  <link name="tool0"/>

  <!-- Robotiq FT 300 body on the flange; its measurement frame 0.02 m along the tool axis. -->
  <joint name="ft300_joint" type="fixed">
    <parent link="tool0"/><child link="ft300_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="ft300_link">
    <inertial><origin xyz="0 0 0.01875"/><mass value="0.3"/><inertia ixx="0.000141" ixy="0" ixz="0" iyy="0.000141" iyz="0" izz="0.000211"/></inertial>
    <visual><origin xyz="0 0 0.01875"/><geometry><cylinder radius="0.0375" length="0.0375"/></geometry><material name="black"/></visual>
  </link>
  <joint name="ft_sensor_joint" type="fixed">
    <parent link="tool0"/><child link="ft_sensor"/>
    <origin xyz="0 0 0.02" rpy="0 0 0"/>
  </joint>
  <link name="ft_sensor"/>

  <!-- Tool rod and foam ball; the ball's far surface, 0.29 m past the flange, is the EE.
       Rod and foam masses are our estimate (no source gives them). -->
  <joint name="tool_rod_joint" type="fixed">
    <parent link="tool0"/><child link="tool_rod"/>
    <origin xyz="0 0 0.1535" rpy="0 0 0"/>
  </joint>
  <link name="tool_rod">
    <inertial><mass value="0.15"/><inertia ixx="0.00068" ixy="0" ixz="0" iyy="0.00068" iyz="0" izz="0.0000169"/></inertial>
    <visual><geometry><cylinder radius="0.015" length="0.233"/></geometry><material name="ur_grey"/></visual>
  </link>
  <joint name="foam_joint" type="fixed">
    <parent link="tool0"/><child link="foam"/>
    <origin xyz="0 0 0.27" rpy="0 0 0"/>
  </joint>
  <link name="foam">
    <inertial><mass value="0.02"/><inertia ixx="3.2e-6" ixy="0" ixz="0" iyy="3.2e-6" iyz="0" izz="3.2e-6"/></inertial>
    <visual><geometry><sphere radius="0.02"/></geometry><material name="foam"/></visual>
    <collision><geometry><sphere radius="0.02"/></geometry></collision>
  </link>
  <joint name="tool_tip_joint" type="fixed">
    <parent link="tool0"/><child link="tool_tip"/>
    <origin xyz="0 0 0.29" rpy="0 0 0"/>
  </joint>
  <link name="tool_tip"/>
</robot>
