<?xml version="1.0"?>
<!--
  Franka Emika Panda on a Clearpath Ridgeback with the foam-tipped tool on its flange (no FT
  sensor). Joint origins from Franka's modified DH table, each row Rx(alpha) Tx(a) Rz(theta)
  Tz(d) as xyz (a, -d sin alpha, d cos alpha), rpy (alpha, 0, 0); limits from Franka's
  joint table; inertials from franka_ros inertial.yaml (Gaz et al.'s identification).
  The planar base is three joints as in models/ur10_ridgeback.urdf: prismatic x, prismatic y
  (world axes), continuous yaw; base_link on the floor under the base centre. The tool is
  the UR10's: rod and foam ball, the foam tip 0.29 m past the flange is the EE (tool_tip).
  Every number and its source: docs/sources.md §7; robot.yaml holds the rest. The links'
  collision cylinders are ours, not Franka's (it publishes meshes only): each covers its
  link's segment of the DH chain, radius 0.06 m (0.05 and 0.045 at the wrist and the flange),
  an estimate of the size of the UR arms' primitives, not a measurement of the Panda.
-->
<robot name="panda_ridgeback">
  <link name="world"/>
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
    <limit velocity="2" effort="1000"/>
  </joint>
  <link name="base_link">
    <inertial><origin xyz="0.012 0.002 0.162" rpy="0 0 0"/><mass value="135"/><inertia ixx="8" ixy="0" ixz="0" iyy="11.3" iyz="0" izz="17.4"/></inertial>
    <collision><origin xyz="0 0 0.16199999999999998" rpy="0 0 0"/><geometry><box size="0.96 0.793 0.288"/></geometry></collision>
  </link>
  <joint name="laser_joint" type="fixed">
    <parent link="base_link"/><child link="laser"/>
    <origin xyz="0.3932 0 0.259" rpy="0 0 0"/>
  </joint>
  <link name="laser"/>
  <joint name="arm_mount_joint" type="fixed">
    <parent link="base_link"/><child link="panda_link0"/>
    <origin xyz="0.27 0.01 0.653" rpy="0 0 0"/>
  </joint>
  <link name="panda_link0">
    <inertial><origin xyz="-0.041018 -0.00014 0.049974" rpy="0 0 0"/><mass value="0.629769"/><inertia ixx="0.00315" ixy="8.2904e-07" ixz="0.00015" iyy="0.00388" iyz="8.2299e-06" izz="0.004285"/></inertial>
    <collision><origin xyz="0 0 0.07" rpy="0 0 0"/><geometry><cylinder radius="0.06" length="0.14"/></geometry></collision>
  </link>
  <joint name="panda_joint1" type="revolute">
    <parent link="panda_link0"/><child link="panda_link1"/>
    <origin xyz="0 0 0.333" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.175" effort="87"/>
  </joint>
  <link name="panda_link1">
    <inertial><origin xyz="0.003875 0.002081 -0.04762" rpy="0 0 0"/><mass value="4.970684"/><inertia ixx="0.70337" ixy="-0.000139" ixz="0.006772" iyy="0.70661" iyz="0.019169" izz="0.009117"/></inertial>
    <collision><origin xyz="0 0 -0.0965" rpy="0 0 0"/><geometry><cylinder radius="0.06" length="0.193"/></geometry></collision>
  </link>
  <joint name="panda_joint2" type="revolute">
    <parent link="panda_link1"/><child link="panda_link2"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-1.7628" upper="1.7628" velocity="2.175" effort="87"/>
  </joint>
  <link name="panda_link2">
    <inertial><origin xyz="-0.003141 -0.02872 0.003495" rpy="0 0 0"/><mass value="0.646926"/><inertia ixx="0.007962" ixy="-0.003925" ixz="0.010254" iyy="0.02811" iyz="0.000704" izz="0.025995"/></inertial>
    <collision><origin xyz="0 -0.158 0" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.06" length="0.316"/></geometry></collision>
  </link>
  <joint name="panda_joint3" type="revolute">
    <parent link="panda_link2"/><child link="panda_link3"/>
    <origin xyz="0 -0.316 0" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.175" effort="87"/>
  </joint>
  <link name="panda_link3">
    <inertial><origin xyz="0.027518 0.039252 -0.066502" rpy="0 0 0"/><mass value="3.228604"/><inertia ixx="0.037242" ixy="-0.004761" ixz="-0.011396" iyy="0.036155" iyz="-0.012805" izz="0.01083"/></inertial>
    <collision><origin xyz="0.04125 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.06" length="0.0825"/></geometry></collision>
  </link>
  <joint name="panda_joint4" type="revolute">
    <parent link="panda_link3"/><child link="panda_link4"/>
    <origin xyz="0.0825 0 0" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3.0718" upper="-0.0698" velocity="2.175" effort="87"/>
  </joint>
  <link name="panda_link4">
    <inertial><origin xyz="-0.05317 0.104419 0.027454" rpy="0 0 0"/><mass value="3.587895"/><inertia ixx="0.025853" ixy="0.007796" ixz="-0.001332" iyy="0.019552" iyz="0.008641" izz="0.028323"/></inertial>
    <collision><origin xyz="-0.0825 0.192 0" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.06" length="0.384"/></geometry></collision>
  </link>
  <joint name="panda_joint5" type="revolute">
    <parent link="panda_link4"/><child link="panda_link5"/>
    <origin xyz="-0.0825 0.384 0" rpy="-1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.61" effort="12"/>
  </joint>
  <link name="panda_link5">
    <inertial><origin xyz="-0.011953 0.041065 -0.038437" rpy="0 0 0"/><mass value="1.225946"/><inertia ixx="0.035549" ixy="-0.002117" ixz="-0.004037" iyy="0.029474" iyz="0.000229" izz="0.008627"/></inertial>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.06"/></geometry></collision>
  </link>
  <joint name="panda_joint6" type="revolute">
    <parent link="panda_link5"/><child link="panda_link6"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-0.0175" upper="3.7525" velocity="2.61" effort="12"/>
  </joint>
  <link name="panda_link6">
    <inertial><origin xyz="0.060149 -0.014117 -0.010517" rpy="0 0 0"/><mass value="1.666555"/><inertia ixx="0.001964" ixy="0.000109" ixz="-0.001158" iyy="0.004354" iyz="0.000341" izz="0.005433"/></inertial>
    <collision><origin xyz="0.044 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.05" length="0.088"/></geometry></collision>
  </link>
  <joint name="panda_joint7" type="revolute">
    <parent link="panda_link6"/><child link="panda_link7"/>
    <origin xyz="0.088 0 0" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.61" effort="12"/>
  </joint>
  <link name="panda_link7">
    <inertial><origin xyz="0.010517 -0.004252 0.061597" rpy="0 0 0"/><mass value="0.735522"/><inertia ixx="0.012516" ixy="-0.000428" ixz="-0.001196" iyy="0.010027" iyz="-0.000741" izz="0.004815"/></inertial>
    <collision><origin xyz="0 0 0.0535" rpy="0 0 0"/><geometry><cylinder radius="0.045" length="0.107"/></geometry></collision>
  </link>
  <joint name="panda_joint8" type="fixed">
    <parent link="panda_link7"/><child link="panda_link8"/>
    <origin xyz="0 0 0.107" rpy="0 0 0"/>
  </joint>
  <link name="panda_link8"/>
  <joint name="tool_rod_joint" type="fixed">
    <parent link="panda_link8"/><child link="tool_rod"/>
    <origin xyz="0 0 0.1535" rpy="0 0 0"/>
  </joint>
  <link name="tool_rod">
    <inertial><mass value="0.15"/><inertia ixx="0.00068" ixy="0" ixz="0" iyy="0.00068" iyz="0" izz="1.69e-05"/></inertial>
  </link>
  <joint name="foam_joint" type="fixed">
    <parent link="panda_link8"/><child link="foam"/>
    <origin xyz="0 0 0.27" rpy="0 0 0"/>
  </joint>
  <link name="foam">
    <inertial><mass value="0.02"/><inertia ixx="3.2e-06" ixy="0" ixz="0" iyy="3.2e-06" iyz="0" izz="3.2e-06"/></inertial>
    <collision><geometry><sphere radius="0.02"/></geometry></collision>
  </link>
  <joint name="tool_tip_joint" type="fixed">
    <parent link="panda_link8"/><child link="tool_tip"/>
    <origin xyz="0 0 0.29" rpy="0 0 0"/>
  </joint>
  <link name="tool_tip"/>
</robot>
