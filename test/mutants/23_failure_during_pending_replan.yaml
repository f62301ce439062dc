rule: a failure due while a re-plan is pending waits for the plan
tests:
- _ctest_glocal_environment_gtest_glocal_environment_test
edits:
- file: src/glocal_environment/src/referee.cpp
  anchor: |2
      else if (!round && injector_.due(t) && !replan_pending_)
  replacement: |2
      else if (!round && injector_.due(t))
