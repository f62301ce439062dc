<?xml version="1.0"?>
<package format="3">
  <name>glocal_clock</name>
  <version>0.1.0</version>
  <description>GLocal clock: a tick barrier over the live agents and the environment (ROS-free
    core) and the clock node publishing ticks and ROS simulated time.</description>
  <maintainer email="glocal@example.org">GLocal developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>glocal_core</depend>
  <depend>glocal_msgs</depend>
  <depend>glocal_ros</depend>
  <depend>roscpp</depend>
  <depend>rosgraph_msgs</depend>
  <test_depend>gtest</test_depend>
</package>
