rule: an agent shrink's bound counts the tasks each route receives
tests:
- _ctest_glocal_planner_gtest_glocal_planner_test
edits:
- file: src/glocal_planner/include/glocal_planner/mutations.h
  anchor: |2
        sketch_.segments[segment].inserted_s += task_duration_[task];
  replacement: |2
        (void)task_duration_;
