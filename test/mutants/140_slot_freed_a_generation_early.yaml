rule: while a generation is bred, the slots of the one it is bred from stay in use
tests:
- _ctest_glocal_planner_gtest_glocal_planner_test
edits:
- file: src/glocal_planner/src/gene_pool.h
  anchor: |2
          if (generation_[cursor_] + 1 < now_) return claim(static_cast<int>(cursor_));
  replacement: |2
          if (generation_[cursor_] < now_) return claim(static_cast<int>(cursor_));
