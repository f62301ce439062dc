rule: a sketch's parent lives as long as the sketch (its genes are the sketch's source)
tests:
- _ctest_glocal_planner_gtest_glocal_planner_test
edits:
- file: src/glocal_planner/src/gene_pool.h
  anchor: |2
        keep(parent);
        parent_[slot] = parent;
  replacement: |2
        parent_[slot] = parent;
