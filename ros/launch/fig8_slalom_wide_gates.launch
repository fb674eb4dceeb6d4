<!-- paper/fig8_slalom_wide_gates.yaml through ROS: sim + controller in lock-step, the
     controller's obstacles from the published scan (sim_controller.launch). -->
<launch>
  <arg name="out" default="results_ros"/>
  <arg name="rviz" default="false"/>
  <include file="$(find mmsim)/launch/sim_controller.launch">
    <arg name="scenario" value="$(find mmsim)/../scenarios/paper/fig8_slalom_wide_gates.yaml"/>
    <arg name="out" value="$(arg out)"/>
    <arg name="rviz" value="$(arg rviz)"/>
  </include>
</launch>
