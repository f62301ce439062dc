rule: task locks last one negotiation round (cleared at the first tick closed after it)
tests:
- _ctest_glocal_environment_gtest_glocal_environment_test
edits:
- file: src/glocal_environment/src/referee.cpp
  anchor: |2
        locks_.clearTaskLocks();  // a task lock lasts for the negotiation round
  replacement: |2
        // a task lock lasts for the negotiation round
