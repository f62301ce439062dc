<?xml version="1.0"?>
<package format="3">
  <name>glocal_environment</name>
  <version>0.1.0</version>
  <description>GLocal environment: ROS-free world bookkeeping, failure injection (paper eq. 5),
    task and planner locks and the result file, plus the environment node.</description>
  <maintainer email="glocal@example.org">GLocal developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>glocal_core</depend>
  <depend>glocal_msgs</depend>
  <depend>glocal_ros</depend>
  <depend>nav_msgs</depend>
  <depend>roscpp</depend>
  <depend>yaml-cpp</depend>
  <test_depend>gtest</test_depend>
</package>
