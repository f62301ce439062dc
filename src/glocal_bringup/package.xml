<?xml version="1.0"?>
<package format="3">
  <name>glocal_bringup</name>
  <version>0.1.0</version>
  <description>How a GLocal mission is started: the launch files (benchmark, agents, replay), the
    parameter files with their defaults, the missions, the RViz configuration and the launcher
    of agents on several machines. The repository keeps launch/ and config/ at its top level;
    this package serves them (symbolic links in the source space, copies in an install space).</description>
  <maintainer email="glocal@example.org">GLocal developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>glocal_agent</exec_depend>
  <exec_depend>glocal_clock</exec_depend>
  <exec_depend>glocal_environment</exec_depend>
  <exec_depend>glocal_fleet</exec_depend>
  <exec_depend>glocal_planner</exec_depend>
  <exec_depend>glocal_viz</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>rosbag</exec_depend>
  <exec_depend>roslaunch</exec_depend>
  <exec_depend>rviz</exec_depend>
</package>
