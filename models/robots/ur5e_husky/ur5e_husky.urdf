<?xml version="1.0"?>
<!--
  UR5e on a Clearpath Husky A200 (differential drive), with a Robotiq FT 300 and the
  foam-tipped tool. The arm as in ur5e_ridgeback.urdf, on the Husky's top plate.
  The planar base is three joints as in models/ur10_ridgeback.urdf: prismatic x, prismatic y
  (world axes), continuous yaw; base_link on the floor under the base centre. The tool is
  the UR10's: rod and foam ball, the foam tip 0.29 m past the flange is the EE (tool_tip).
  Every number and its source: docs/sources.md §7; robot.yaml holds the rest.
-->
<robot name="ur5e_husky">
  <link name="world"/>
  <joint name="base_x_joint" type="prismatic">
    <parent link="world"/><child link="base_x_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <limit lower="-1000" upper="1000" velocity="1" effort="1000"/>
  </joint>
  <link name="base_x_link"/>
  <joint name="base_y_joint" type="prismatic">
    <parent link="base_x_link"/><child link="base_y_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-1000" upper="1000" velocity="1" effort="1000"/>
  </joint>
  <link name="base_y_link"/>
  <joint name="base_yaw_joint" type="continuous">
    <parent link="base_y_link"/><child link="base_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit velocity="2" effort="1000"/>
  </joint>
  <link name="base_link">
    <inertial><origin xyz="0 0 0.2535" rpy="0 0 0"/><mass value="50"/><inertia ixx="2.1246208333333336" ixy="0" ixz="0" iyy="4.337954166666667" iyz="0" izz="5.954166666666667"/></inertial>
    <collision><origin xyz="0 0 0.2535" rpy="0 0 0"/><geometry><box size="0.99 0.67 0.247"/></geometry></collision>
  </link>
  <joint name="laser_joint" type="fixed">
    <parent link="base_link"/><child link="laser"/>
    <origin xyz="0.4 0 0.412" rpy="0 0 0"/>
  </joint>
  <link name="laser"/>
  <joint name="arm_mount_joint" type="fixed">
    <parent link="base_link"/><child link="ur5e_base_link"/>
    <origin xyz="0.0812 0 0.377" rpy="0 0 0"/>
  </joint>
  <link name="ur5e_base_link"/>
  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="ur5e_base_link"/><child link="shoulder_link"/>
    <origin xyz="0 0 0.1625" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="150"/>
  </joint>
  <link name="shoulder_link">
    <inertial><origin xyz="0 -0.00193 -0.02561" rpy="0 0 0"/><mass value="3.761"/><inertia ixx="0.010436775" ixy="0" ixz="0" iyy="0.010436775" iyz="0" izz="0.006769799999999999"/></inertial>
    <collision><geometry><cylinder radius="0.06" length="0.15"/></geometry></collision>
  </link>
  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="shoulder_link"/><child link="upper_arm_link"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="150"/>
  </joint>
  <link name="upper_arm_link">
    <inertial><origin xyz="-0.2125 0 0.11336" rpy="0 1.5707963267948966 0"/><mass value="8.058"/><inertia ixx="0.1271639695" ixy="0" ixz="0" iyy="0.1271639695" iyz="0" izz="0.011748564"/></inertial>
    <collision><origin xyz="-0.2125 0 0.11336" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.054" length="0.425"/></geometry></collision>
  </link>
  <joint name="elbow_joint" type="revolute">
    <parent link="upper_arm_link"/><child link="forearm_link"/>
    <origin xyz="-0.425 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" velocity="3.141592653589793" effort="150"/>
  </joint>
  <link name="forearm_link">
    <inertial><origin xyz="-0.2422 0 0.0265" rpy="0 1.5707963267948966 0"/><mass value="2.846"/><inertia ixx="0.037619575886666666" ixy="0" ixz="0" iyy="0.037619575886666666" iyz="0" izz="0.0022768000000000003"/></inertial>
    <collision><origin xyz="-0.1961 0 0.0265" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.04" length="0.3922"/></geometry></collision>
  </link>
  <joint name="wrist_1_joint" type="revolute">
    <parent link="forearm_link"/><child link="wrist_1_link"/>
    <origin xyz="-0.3922 0 0.1333" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="28"/>
  </joint>
  <link name="wrist_1_link">
    <inertial><origin xyz="0 -0.01634 -0.0018" rpy="0 0 0"/><mass value="1.37"/><inertia ixx="0.0016233072916666672" ixy="0" ixz="0" iyy="0.0016233072916666672" iyz="0" izz="0.00096328125"/></inertial>
  </link>
  <joint name="wrist_2_joint" type="revolute">
    <parent link="wrist_1_link"/><child link="wrist_2_link"/>
    <origin xyz="0 -0.0997 0" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="28"/>
  </joint>
  <link name="wrist_2_link">
    <inertial><origin xyz="0 0.01634 -0.0018" rpy="0 0 0"/><mass value="1.3"/><inertia ixx="0.0015403645833333337" ixy="0" ixz="0" iyy="0.0015403645833333337" iyz="0" izz="0.0009140624999999999"/></inertial>
  </link>
  <joint name="wrist_3_joint" type="revolute">
    <parent link="wrist_2_link"/><child link="wrist_3_link"/>
    <origin xyz="0 0.0996 0" rpy="1.5707963267948966 3.141592653589793 3.141592653589793"/><axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="28"/>
  </joint>
  <link name="wrist_3_link">
    <inertial><origin xyz="0 0 -0.001159" rpy="0 0 0"/><mass value="0.365"/><inertia ixx="0.00016452374999999998" ixy="0" ixz="0" iyy="0.00016452374999999998" iyz="0" izz="0.000256640625"/></inertial>
  </link>
  <joint name="flange_joint" type="fixed">
    <parent link="wrist_3_link"/><child link="flange"/>
    <origin xyz="0 0 0" rpy="0 -1.5707963267948966 -1.5707963267948966"/>
  </joint>
  <link name="flange"/>
  <joint name="tool0_joint" type="fixed">
    <parent link="flange"/><child link="tool0"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 1.5707963267948966"/>
  </joint>
  <link name="tool0"/>
  <joint name="ft300_joint" type="fixed">
    <parent link="tool0"/><child link="ft300_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="ft300_link">
    <inertial><origin xyz="0 0 0.01875" rpy="0 0 0"/><mass value="0.3"/><inertia ixx="0.000141" ixy="0" ixz="0" iyy="0.000141" iyz="0" izz="0.000211"/></inertial>
    <collision><origin xyz="0 0 0.01875" rpy="0 0 0"/><geometry><cylinder radius="0.0375" length="0.0375"/></geometry></collision>
  </link>
  <joint name="ft_sensor_joint" type="fixed">
    <parent link="tool0"/><child link="ft_sensor"/>
    <origin xyz="0 0 0.02" rpy="0 0 0"/>
  </joint>
  <link name="ft_sensor"/>
  <joint name="tool_rod_joint" type="fixed">
    <parent link="tool0"/><child link="tool_rod"/>
    <origin xyz="0 0 0.1535" rpy="0 0 0"/>
  </joint>
  <link name="tool_rod">
    <inertial><mass value="0.15"/><inertia ixx="0.00068" ixy="0" ixz="0" iyy="0.00068" iyz="0" izz="1.69e-05"/></inertial>
  </link>
  <joint name="foam_joint" type="fixed">
    <parent link="tool0"/><child link="foam"/>
    <origin xyz="0 0 0.27" rpy="0 0 0"/>
  </joint>
  <link name="foam">
    <inertial><mass value="0.02"/><inertia ixx="3.2e-06" ixy="0" ixz="0" iyy="3.2e-06" iyz="0" izz="3.2e-06"/></inertial>
    <collision><geometry><sphere radius="0.02"/></geometry></collision>
  </link>
  <joint name="tool_tip_joint" type="fixed">
    <parent link="tool0"/><child link="tool_tip"/>
    <origin xyz="0 0 0.29" rpy="0 0 0"/>
  </joint>
  <link name="tool_tip"/>
</robot>
