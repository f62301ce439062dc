rule: 'motion navigation: a robot whose tf pose is not updated for agent/pose_timeout_s has failed'
tests:
- _ctest_glocal_system_tests_rostest_navigation__setting_faults.test
edits:
- file: src/glocal_agent/src/navigation_client.cpp
  anchor: |2
        if (posed_ && wallNow() - stamp_seen_wall_ > pose_timeout_s_) {
  replacement: |2
        if (false) {
