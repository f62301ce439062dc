<?xml version="1.0"?>
<package format="3">
  <name>glocal_agent</name>
  <version>0.1.0</version>
  <description>GLocal operative agent: ROS-free core (four-state machine, motion, willingness to
    interact, negotiation decisions) and the agent node, one per robot.</description>
  <maintainer email="glocal@example.org">GLocal developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>actionlib</depend>
  <depend>geometry_msgs</depend>
  <depend>glocal_core</depend>
  <depend>glocal_msgs</depend>
  <depend>glocal_planner</depend>
  <depend>glocal_ros</depend>
  <depend>move_base_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>roscpp</depend>
  <depend>tf2_ros</depend>
  <test_depend>gtest</test_depend>
  <test_depend>rostest</test_depend>
  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
