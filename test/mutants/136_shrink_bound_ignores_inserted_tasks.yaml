rule: an agent shrink's bound counts the tasks each route receives
tests:
- _ctest_glocal_planner_gtest_glocal_planner_test
edits:
- file: src/glocal_planner/src/mutations.cpp
  anchor: |2
          sketch_.inserted_s[segment] += task_duration_[task];
  replacement: |2
          (void)task_duration_;
