rule: the task locks of an agent declared failed are released at once
tests:
- _ctest_glocal_environment_gtest_glocal_environment_test
edits:
- file: src/glocal_environment/src/referee.cpp
  anchor: |2
      locks_.releaseTasksOf(name);
  replacement: ""
