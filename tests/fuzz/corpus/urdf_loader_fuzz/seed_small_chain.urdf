<robot name="small">
<link name="world"/>
<link name="l0"/>
<joint name="j0" type="prismatic"><parent link="world"/><child link="l0"/><origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="1 0 0"/><limit lower="-3" upper="3" velocity="1" effort="10"/></joint>
<link name="l1"/>
<joint name="j1" type="prismatic"><parent link="l0"/><child link="l1"/><origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" velocity="1" effort="10"/></joint>
<link name="l2"/>
<joint name="j2" type="continuous"><parent link="l1"/><child link="l2"/><origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" velocity="1" effort="10"/></joint>
<link name="l3"/>
<joint name="j3" type="revolute"><parent link="l2"/><child link="l3"/><origin xyz="0 0.1 0.2" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" velocity="1" effort="10"/></joint>
<link name="l4"/>
<joint name="j4" type="revolute"><parent link="l3"/><child link="l4"/><origin xyz="0 0.1 0.2" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" velocity="1" effort="10"/></joint>
<link name="l5"/>
<joint name="j5" type="revolute"><parent link="l4"/><child link="l5"/><origin xyz="0 0.1 0.2" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" velocity="1" effort="10"/></joint>
<link name="l6"/>
<joint name="j6" type="revolute"><parent link="l5"/><child link="l6"/><origin xyz="0 0.1 0.2" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" velocity="1" effort="10"/></joint>
<link name="l7"/>
<joint name="j7" type="revolute"><parent link="l6"/><child link="l7"/><origin xyz="0 0.1 0.2" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" velocity="1" effort="10"/></joint>
<link name="l8"/>
<joint name="j8" type="revolute"><parent link="l7"/><child link="l8"/><origin xyz="0 0.1 0.2" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" velocity="1" effort="10"/></joint>
<link name="tool_tip"/>
<joint name="tip" type="fixed"><parent link="l8"/><child link="tool_tip"/><origin xyz="0 0 0.29" rpy="0 1.5707963 0"/></joint>
</robot>
