<?xml version="1.0"?>
<package format="3">
  <name>glocal_planner</name>
  <version>0.1.0</version>
  <description>The paper's Genetic-Algorithm planner for the relaxed Extended Colored TSP
    (ROS-free library), the glocal_plan command-line planner and the planner node.</description>
  <maintainer email="glocal@example.org">GLocal developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>glocal_core</depend>
  <depend>glocal_msgs</depend>
  <depend>glocal_ros</depend>
  <depend>roscpp</depend>
  <depend>yaml-cpp</depend>
  <test_depend>gtest</test_depend>
</package>
