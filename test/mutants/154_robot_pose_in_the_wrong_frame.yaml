rule: 'a robot''s pose is the tf frame map -> <robot>/base_footprint'
tests:
- _ctest_glocal_ros_gtest_glocal_ros_test
- _ctest_glocal_system_tests_rostest_map.test
edits:
- file: src/glocal_ros/src/map_messages.cpp
  anchor: |2
      pose.header.frame_id = "map";
  replacement: |2
      pose.header.frame_id = "odom";
