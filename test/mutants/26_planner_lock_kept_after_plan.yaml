rule: the planner lock is released when the new plan takes effect
tests:
- _ctest_glocal_environment_gtest_glocal_environment_test
edits:
- file: src/glocal_environment/src/referee.cpp
  anchor: |2
        locks_.plannerDone();
  replacement: ""
