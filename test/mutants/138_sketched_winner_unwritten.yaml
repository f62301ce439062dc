rule: a tournament's winner is written before it is mutated or shared (a sketch wins outright with tournaments of one)
tests:
- _ctest_glocal_planner_gtest_glocal_planner_test
edits:
- file: src/glocal_planner/src/genetic_planner.cpp
  anchor: |2
        if (current[winner].sketched) children.settle(current[winner]);  // a parent, or shared
  replacement: |2
        (void)0;
