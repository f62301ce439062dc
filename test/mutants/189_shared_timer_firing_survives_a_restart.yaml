rule: a firing posted before a member's stop does not run after the member is started again (it is due a period after the restart)
tests:
- _ctest_glocal_ros_rostest_test_shared_timers.test
edits:
- file: src/glocal_ros/src/shared_timers.cpp
  anchor: |2
      ++member_->generation;  // a firing already posted checks it
  replacement: |2
      (void)member_->generation;  // a firing already posted checks it
