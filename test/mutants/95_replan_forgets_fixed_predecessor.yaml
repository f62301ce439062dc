rule: a successor of a task in progress is bound to that task's agent in a re-plan
tests:
- _ctest_glocal_core_gtest_glocal_core_test
edits:
- file: src/glocal_core/src/planning_problem.cpp
  anchor: |2
            pin = fixed_on[t];
  replacement: |2
            (void)pin;
