rule: enhanced 2-opt looks from a task both ways (its successor's and its predecessor's edge), so the start routes have no improving 2-opt move
tests:
- _ctest_glocal_planner_gtest_glocal_planner_test
edits:
- file: src/glocal_planner/src/enhanced_two_opt.cpp
  anchor: |2
        moves += tryTwoOpt(a, r, x, true) || tryTwoOpt(a, r, x, false) || tryEndReversal(a, r, x);
  replacement: |2
        moves += tryTwoOpt(a, r, x, true) || tryEndReversal(a, r, x);
