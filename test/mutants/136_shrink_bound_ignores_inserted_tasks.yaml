rule: an agent shrink's bound counts the tasks each route receives
tests:
- _ctest_glocal_planner_gtest_glocal_planner_test
edits:
- file: src/glocal_planner/src/evaluator_bound.cpp
  anchor: |2
        bound[ins.segment] += duration_[static_cast<std::size_t>(ins.task)];
  replacement: |2
        (void)ins;
