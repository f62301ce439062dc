rule: the GA evaluator ends every route at the nearest depot
tests:
- _ctest_glocal_planner_gtest_glocal_planner_test
edits:
- file: src/glocal_planner/src/evaluator.cpp
  anchor: |2
        for (std::size_t a = 0; a < m; ++a) home_leg_[from * m + a] = table_.endTime(static_cast<int>(a), node);
  replacement: |2
        for (std::size_t a = 0; a < m; ++a) home_leg_[from * m + a] = 0.0 * node;
