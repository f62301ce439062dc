rule: tournament selection prefers the lower makespan
tests:
- _ctest_glocal_planner_gtest_glocal_planner_test
edits:
- file: src/glocal_planner/src/genetic_planner.cpp
  anchor: |2
          const int take = -static_cast<int>((r < w) | ((r == w) & (rival < winner)));  // all ones or 0
  replacement: |2
          const int take = -static_cast<int>((r > w) | ((r == w) & (rival < winner)));  // all ones or 0
