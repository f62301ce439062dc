rule: task swap swaps
tests:
- _ctest_glocal_planner_gtest_glocal_planner_test
edits:
- file: src/glocal_planner/src/mutations.cpp
  anchor: |2
          std::swap(genes[i], genes[j]);  // agent genes stay where they are
  replacement: |2
          // agent genes stay where they are
