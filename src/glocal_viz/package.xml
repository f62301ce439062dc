<?xml version="1.0"?>
<package format="3">
  <name>glocal_viz</name>
  <version>0.1.0</version>
  <description>GLocal visualization: what a mission looks like as RViz markers (ROS-free core) and
    the viz node, driven only by the system's own topics (live or from a bag).</description>
  <maintainer email="glocal@example.org">GLocal developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>geometry_msgs</depend>
  <depend>glocal_core</depend>
  <depend>glocal_msgs</depend>
  <depend>glocal_ros</depend>
  <depend>roscpp</depend>
  <depend>visualization_msgs</depend>
  <exec_depend>rviz</exec_depend>
  <test_depend>gtest</test_depend>
</package>
