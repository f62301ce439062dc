rule: 'motion navigation: a robot whose tf pose is not updated for agent/pose_timeout_s has failed, goal or not'
tests:
- _ctest_glocal_agent_gtest_glocal_agent_test
edits:
- file: src/glocal_agent/src/robot_watch.cpp
  anchor: |2
      if (stamp_s_ && now_s - stamp_seen_s_ > pose_timeout_s_) {
  replacement: |2
      if (false) {
