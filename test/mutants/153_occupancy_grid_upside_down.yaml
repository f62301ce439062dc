rule: 'the map topic holds the map as its file has it, row 0 at the bottom (the origin)'
tests:
- _ctest_glocal_ros_gtest_glocal_ros_test
edits:
- file: src/glocal_ros/src/map_messages.cpp
  anchor: |2
      for (std::size_t i = 0; i < map.blocked.size(); ++i) msg.data[i] = map.blocked[i] ? 100 : 0;
  replacement: |2
      for (std::size_t i = 0; i < map.blocked.size(); ++i) msg.data[map.blocked.size() - 1 - i] = map.blocked[i] ? 100 : 0;
