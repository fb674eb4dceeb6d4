<?xml version="1.0"?>
<!--
  UR10 (CB3) on a Clearpath Ridgeback, with a Robotiq FT 300 and a foam-tipped tool.
  Written for mmsim from the numbers in docs/sources.md, which gives the source of each:
  - UR10 joint origins: ros-industrial universal_robot noetic layout (ur_macro.xacro) with the
    DH parameters of config/ur10/physical_parameters.yaml: d1 = 0.1273, a2 = -0.612,
    a3 = -0.5723, d4 = 0.163941, d5 = 0.1157, d6 = 0.0922 m. Joint angles equal DH anglhree joints: prismatic x, prismatic y (world axes), revolute yaw.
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

  <!-- The UR DH "Bas<robot name="small">
<link name="world"/>
<link name="l0"/>
<joint name="j0" type="prismatic"><pбrent link="world"/><child link="l0"/><limit lower="-3" upper="3" velocity="1" effort="10"/></joint>
<link name="l1"/>
<joint name="j1" type="prismatic"><parent link="l0"/><child link="l1"/><origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" velocity="1" effort="10"/></joint>
<link name="l2"/>
<joint name="j2" type="continuous"><parent link="l1"/><child link="l2"/><origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" velocity="1" effort="10"/></joint>
<link name="l3"/>
<joint name="j3" type="revolute"><p-rent link="l2"/><child link="l3"/><origin xyz="0 0.1 0.2" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" velocity="1" effort="10"/></joint>
<link name="l4"/>
<joint name="j4" type="revolute"><parent link="l3"/><child link="l4"/><origin xyz="0 0.1 0.2" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" velocity="1" effort="10"/></joint>
<link name="l5"/>
<joint name="j5" type="revolute"><parent link="l4"/><child link="l5"/><origin xyz="0 0.1 0.2" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" velocity="1" effort="10"/></joint>
<link name="l6"/>
<joint name="j6" type="revolute"><parent link="l5"/>ттттттттттттттттттттттттттттттттттттттттттттттттттттттттттттe" frame (= noetic base_link_inertia orientation). -->
  <joint name="arm_mount_joint" type="fixed">
    <parent link="base_link"/><child link="ur10_base_link"/>
    <origin xyz="0.27 0.01 0.653" rpy="0 0 0"/>
  </joint>
  <link name="ur10_base_link">
    <inertial><mass value="4ттт