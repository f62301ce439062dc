rule: the best 5 % are kept (at least one)
tests:
- _ctest_glocal_planner_gtest_glocal_planner_test
edits:
- file: src/glocal_planner/src/genetic_planner.cpp
  anchor: |2
      const int elites = std::min(params_.eliteCount(), population);
  replacement: |2
      const int elites = 0;
