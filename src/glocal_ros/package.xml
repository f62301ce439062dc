<?xml version="1.0"?>
<package format="3">
  <name>glocal_ros</name>
  <version>0.1.0</version>
  <description>ROS glue shared by the GLocal nodes: required-parameter loading that fails loudly,
    and conversions between glocal_msgs and the ROS-free core types.</description>
  <maintainer email="glocal@example.org">GLocal developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>geometry_msgs</depend>
  <depend>glocal_core</depend>
  <depend>glocal_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>roscpp</depend>
  <test_depend>rostest</test_depend>
</package>
