rule: a chromosome copied into the next generation keeps its slot (it is not recycled while in use)
tests:
- _ctest_glocal_planner_gtest_glocal_planner_test
edits:
- file: src/glocal_planner/src/genetic_planner.cpp
  anchor: |2
          pool.keep(next[k].slot);
  replacement: |2
          (void)0;
