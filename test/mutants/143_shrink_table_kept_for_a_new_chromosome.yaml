rule: a recycled slot's shrink table is worked out again for its new chromosome
tests:
- _ctest_glocal_planner_gtest_glocal_planner_test
edits:
- file: src/glocal_planner/src/gene_pool.h
  anchor: |2
        tables_[slot].valid = false;
  replacement: |2
        (void)0;
