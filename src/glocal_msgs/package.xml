<?xml version="1.0"?>
<package format="3">
  <name>glocal_msgs</name>
  <version>0.1.0</version>
  <description>Messages and services of the GLocal multi-robot re-planning suite: help requests,
    willingness replies, task and planner locks, re-plan requests and plans, the clock barrier,
    agent and world state, failure notices and the mission result.</description>
  <maintainer email="glocal@example.org">GLocal developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>
</package>
