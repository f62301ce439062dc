rule: enhanced 2-opt keeps the positions of the tasks it reverses (later moves and insertions read them)
tests:
- _ctest_glocal_planner_gtest_glocal_planner_test
edits:
- file: src/glocal_planner/src/enhanced_two_opt.cpp
  anchor: |2
        place(a, r, lo, hi + 1);
  replacement: |2
        place(a, r, lo, hi);
