rule: a shared timer whose members were all stopped ticks again when one is started (the keyframe retry of a waiting tick would never fire)
tests:
- _ctest_glocal_ros_rostest_test_shared_timers.test
edits:
- file: src/glocal_ros/src/shared_timers.cpp
  anchor: |2
        g.timer.start();  // nothing when it ticks
  replacement: |2
        (void)g;
