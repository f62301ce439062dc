rule: a stopped member of a shared timer runs no firing posted before the stop
tests:
- _ctest_glocal_ros_rostest_test_shared_timers.test
edits:
- file: src/glocal_ros/src/shared_timers.cpp
  anchor: |2
          if (!member_->started.load()) return Success;
  replacement: |2
          if (false) return Success;
