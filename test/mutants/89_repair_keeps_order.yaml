rule: the precedence repair refills a group's slots in an order that keeps every pair
tests:
- _ctest_glocal_planner_gtest_glocal_planner_test
edits:
- file: src/glocal_planner/src/precedence_repair.cpp
  anchor: |2
        reorder(g, route);
  replacement: |2
        (void)route;
