rule: 'motion navigation: only goal failures in a row fail the robot (a reached goal resets the count)'
tests:
- _ctest_glocal_agent_gtest_glocal_agent_test
edits:
- file: src/glocal_agent/src/robot_watch.cpp
  anchor: |2
        failures_in_a_row_ = 0;
  replacement: |2
        (void)0;
