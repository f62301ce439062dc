rule: a world update carries the whole entry of an agent whose route changed (not only its motion)
tests:
- _ctest_glocal_ros_gtest_glocal_ros_test
edits:
- file: src/glocal_ros/src/world_update_messages.cpp
  anchor: |2
             a.allocated_tasks == b.allocated_tasks && a.completed_now == b.completed_now &&
  replacement: |2
             a.completed_now == b.completed_now &&
