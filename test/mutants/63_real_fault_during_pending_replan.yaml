rule: a real fault is announced only once a pending re-plan has taken effect, one tick later
tests:
- _ctest_glocal_environment_gtest_glocal_environment_test
edits:
- file: src/glocal_environment/src/referee.cpp
  anchor: |2
      if (!round && !faults_.empty() && !replan_pending_ && !out.replan_delivered)
  replacement: |2
      if (!round && !faults_.empty())
