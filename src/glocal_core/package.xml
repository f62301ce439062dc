<?xml version="1.0"?>
<package format="3">
  <name>glocal_core</name>
  <version>0.1.0</version>
  <description>ROS-free core of GLocal: mission model, mission/plan YAML I/O with validation,
    TSPLIB import, route time and makespan, mid-mission planning state, the paper's instance
    generator and a portable seeded RNG.</description>
  <maintainer email="glocal@example.org">GLocal developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>boost</depend>
  <depend>yaml-cpp</depend>
  <test_depend>gtest</test_depend>
</package>
