<!-- mmsim ros controller against the real robot's drivers (docs/ros.md, topic map): the
     remappings below take the drivers' topics. NOT for use as is: the controller node runs in
     lock-step only today (one message per topic per tick, as mmsim ros sim sends them); the
     drivers' own rates (joint states 125/500 Hz, FT 100 Hz, Vicon at its own) need the
     free-running mode docs/ros.md lists as not done, and the wrench must be turned into the
     world frame first. Start ur_robot_driver's joint_group_vel_controller before (it loads
     stopped). -->
<launch>
  <arg name="scenario"/>
  <node name="mmsim_controller" pkg="mmsim" type="mmsim" output="screen"
        args="ros controller $(arg scenario)">
    <remap from="cmd_vel" to="/ridgeback/cmd_vel"/>
    <remap from="joint_group_vel_controller/command" to="/ur10/joint_group_vel_controller/command"/>
    <remap from="joint_states" to="/ur10/joint_states"/>
    <remap from="vicon/ridgeback/ridgeback" to="/vicon/ThingBase2/ThingBase2"/>
    <remap from="robotiq_ft_wrench" to="/robotiq_ft_wrench_world"/>
    <!-- The scenario's controller section, overridden as parameters, e.g.: -->
    <!-- <param name="controller/Q" value="100"/> -->
  </node>
</launch>
