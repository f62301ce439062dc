rule: the tick stops waiting for an agent declared failed
tests:
- _ctest_glocal_environment_gtest_glocal_environment_test
edits:
- file: src/glocal_environment/src/referee.cpp
  anchor: |2
      world_.markBroken(agent);
  replacement: ""
