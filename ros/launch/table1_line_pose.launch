<!-- paper/table1/line_pose.yaml through ROS: sim + controller in lock-step (sim_controller.launch). -->
<launch>
  <arg name="out" default="results_ros"/>
  <arg name="rviz" default="false"/>
  <include file="$(find mmsim)/launch/sim_controller.launch">
    <arg name="scenario" value="$(find mmsim)/../scenarios/paper/table1/line_pose.yaml"/>
    <arg name="out" value="$(arg out)"/>
    <arg name="rviz" value="$(arg rviz)"/>
  </include>
</launch>
