<?xml version="1.0"?>
<package format="3">
  <name>glocal_sim</name>
  <version>0.1.0</version>
  <description>glocal_sim: the GLocal system in one process without a ROS master, driving the same
    ROS-free cores as the nodes (agent cores, negotiator, referee, GA), for fast experiments.</description>
  <maintainer email="glocal@example.org">GLocal developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>glocal_core</depend>
  <depend>glocal_agent</depend>
  <depend>glocal_environment</depend>
  <depend>glocal_planner</depend>
  <test_depend>gtest</test_depend>
</package>
