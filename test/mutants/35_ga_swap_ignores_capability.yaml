rule: every mutation keeps each task with a capable agent (swap)
tests:
- _ctest_glocal_planner_gtest_glocal_planner_test
edits:
- file: src/glocal_planner/src/mutations.cpp
  anchor: |2
        if (owner_i == owner_j || (capable(owner_i, genes[j]) && capable(owner_j, genes[i]))) {
  replacement: |2
        if (owner_i == owner_j || true) {
