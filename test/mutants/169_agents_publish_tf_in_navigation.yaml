rule: 'motion navigation: the robot''s navigation publishes its tf, its agent does not'
tests:
- _ctest_glocal_system_tests_rostest_navigation__setting_faults.test
edits:
- file: src/glocal_agent/src/agent_node_outputs.cpp
  anchor: |2
        drive(state);
      } else {
  replacement: |2
        drive(state);
        publishPose(state, now);
      } else {
