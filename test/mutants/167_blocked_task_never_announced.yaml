rule: 'a task a robot could not reach is announced to everybody and repaired like a partial failure'
tests:
- _ctest_glocal_environment_gtest_glocal_environment_test
edits:
- file: src/glocal_environment/src/referee.cpp
  anchor: |2
      else if (!round && !blocked_.empty() && !replan_pending_ && !out.replan_delivered)
  replacement: |2
      else if (false)
