<?xml version="1.0"?>
<package format="3">
  <name>glocal_system_tests</name>
  <version>0.1.0</version>
  <description>rostest integration tests of the whole GLocal system: missions with and without
    failures under both approaches, local repair and planner fallback, lock exclusivity, the clock
    barrier, and launch-time rejection of bad input.</description>
  <maintainer email="glocal@example.org">GLocal developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <test_depend>glocal_agent</test_depend>
  <test_depend>glocal_bringup</test_depend>
  <test_depend>glocal_clock</test_depend>
  <test_depend>glocal_environment</test_depend>
  <test_depend>glocal_fleet</test_depend>
  <test_depend>glocal_msgs</test_depend>
  <test_depend>glocal_planner</test_depend>
  <test_depend>glocal_viz</test_depend>
  <test_depend>rospy</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>move_base_msgs</test_depend>
  <test_depend>nav_msgs</test_depend>
  <test_depend>actionlib</test_depend>
  <test_depend>tf2_ros</test_depend>
  <test_depend>tf2_msgs</test_depend>
  <test_depend>rosgraph_msgs</test_depend>
  <test_depend>visualization_msgs</test_depend>
</package>
