rule: a member of a shared timer fires a period after it started, not at the next tick of the shared timer (a keyframe retry asked for at once)
tests:
- _ctest_glocal_core_gtest_glocal_core_test
- _ctest_glocal_ros_rostest_test_shared_timers.test
edits:
- file: src/glocal_core/src/shared_schedule.cpp
  anchor: |2
      members_[id] = Member{period_s, now_s + period_s, started};
  replacement: |2
      members_[id] = Member{period_s, now_s, started};
