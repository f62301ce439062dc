rule: an elite copied into the next generation keeps its slot
tests:
- _ctest_glocal_planner_gtest_glocal_planner_test
edits:
- file: src/glocal_planner/src/genetic_planner.cpp
  anchor: |2
          pool.keep(next[e].slot);
  replacement: |2
          (void)0;
