<?xml version="1.0"?>
<!-- A ROS package only so that roslaunch finds the launch files and the mmsim wrapper
     (ROS_PACKAGE_PATH=<this folder>); nothing here is built by catkin. -->
<package format="2">
  <name>mmsim</name>
  <version>0.1.0</version>
  <description>mmsim's ROS 1 bridge: the testbed as a ROS robot, the controller as a ROS node</description>
  <maintainer email="mmsim@example.invalid">mmsim</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
</package>
