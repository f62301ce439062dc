rule: an agent shrink gives each task to a capable remaining agent, uniformly in chromosome order (the victim skipped)
tests:
- _ctest_glocal_planner_gtest_glocal_planner_test
edits:
- file: src/glocal_planner/src/mutations.cpp
  anchor: |2
          const int segment = table.list[row + static_cast<std::size_t>(r + ((skipped >= 0) & (r >= skipped)))];
  replacement: |2
          const int segment = table.list[row + static_cast<std::size_t>(r + ((skipped >= 0) & (r > skipped)))];
