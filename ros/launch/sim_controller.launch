<!-- mmsim ros sim + mmsim ros controller on one scenario, in lock-step, with sim time.
     ROS_PACKAGE_PATH=<repo>/ros roslaunch mmsim sim_controller.launch scenario:=FILE
     Outputs go to $(arg out)/<name>/ as for `mmsim run`. -->
<launch>
  <arg name="scenario"/>
  <arg name="out" default="results_ros"/>
  <!-- Extra flags of mmsim ros sim, e.g. a bag file or real time (see docs/ros.md). -->
  <arg name="sim_args" default=""/>
  <arg name="controller" default="true"/>
  <arg name="rviz" default="false"/>
  <param name="/use_sim_time" value="true"/>

  <node name="mmsim_sim" pkg="mmsim" type="mmsim" output="screen" required="true"
        args="ros sim $(arg scenario) --out $(arg out) $(arg sim_args)"/>
  <node if="$(arg controller)" name="mmsim_controller" pkg="mmsim" type="mmsim" output="screen"
        args="ros controller $(arg scenario)"/>
  <param if="$(arg rviz)" name="robot_description"
         textfile="$(find mmsim)/../models/ur10_ridgeback.urdf"/>
  <node if="$(arg rviz)" name="rviz" pkg="rviz" type="rviz"
        args="-d $(find mmsim)/rviz/mmsim.rviz"/>
</launch>
