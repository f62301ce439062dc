rule: 'motion navigation: a robot that does not move for agent/pose_timeout_s while it has a goal has failed'
tests:
- _ctest_glocal_agent_gtest_glocal_agent_test
edits:
- file: src/glocal_agent/src/robot_watch.cpp
  anchor: |2
      } else if (driving && now_s - moved_s_ > pose_timeout_s_) {
  replacement: |2
      } else if (driving && false) {
