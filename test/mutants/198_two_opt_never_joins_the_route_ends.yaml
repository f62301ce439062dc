rule: enhanced 2-opt tries the moves that give a task an edge to its route's start or end (no neighbour list holds them), so the start routes have no improving 2-opt move
tests:
- _ctest_glocal_planner_gtest_glocal_planner_test
edits:
- file: src/glocal_planner/src/enhanced_two_opt.cpp
  anchor: |2
        moves += tryTwoOpt(a, r, x, true) || tryTwoOpt(a, r, x, false) || tryEndReversal(a, r, x);
  replacement: |2
        moves += tryTwoOpt(a, r, x, true) || tryTwoOpt(a, r, x, false);
