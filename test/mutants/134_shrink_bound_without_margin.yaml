rule: an agent shrink's bound never exceeds its child's computed objective (a margin covers the float rounding)
tests:
- _ctest_glocal_planner_gtest_glocal_planner_test
edits:
- file: src/glocal_planner/src/evaluator_bound.cpp
  anchor: |2
    constexpr double kMargin = 1e-9;
  replacement: |2
    constexpr double kMargin = 0.0;
