<!-- mmsim ros controller against the real robot's drivers (docs/ros.md, topic map), free-running
     at 125 Hz from the latest message of each topic, with the drivers' topics remapped.
     Untested on the robot: the Robotiq wrench must first be rotated into the world frame
     and negated (robotiq_ft_wrench_world below: no node here does that yet). Start
     ur_robot_driver's joint_group_vel_controller before (it loads stopped). -->
<launch>
  <arg name="scenario"/>
  <node name="mmsim_controller" pkg="mmsim" type="mmsim" output="screen"
        args="ros controller $(arg scenario) --free-running">
    <remap from="cmd_vel" to="/ridgeback/cmd_vel"/>
    <remap from="joint_group_vel_controller/command" to="/ur10/joint_group_vel_controller/command"/>
    <remap from="joint_states" to="/ur10/joint_states"/>
    <remap from="vicon/ridgeback/ridgeback" to="/vicon/ThingBase2/ThingBase2"/>
    <remap from="robotiq_ft_wrench" to="/robotiq_ft_wrench_world"/>
    <!-- The scenario's controller section, overridden as parameters, e.g.: -->
    <!-- <param name="controller/Q" value="100"/> -->
  </node>
</launch>
