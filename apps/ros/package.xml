<?xml version="1.0"?>
<!-- Lets roslaunch find the nodes (ROS_PACKAGE_PATH, see README.md); the build itself is plain CMake. -->
<package format="2">
  <name>robovision_ros</name>
  <version>0.1.0</version>
  <description>ROS 1 nodes of the RoboVision robot apps: sequence_player, flypi_node, wheelpi_node, arm_node, arm_sim_node.</description>
  <maintainer email="maintainers@users.noreply.github.com">RoboVision maintainers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>std_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>visualization_msgs</depend>
</package>
