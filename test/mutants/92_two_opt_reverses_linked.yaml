rule: enhanced 2-opt never reverses a stretch holding two linked tasks
tests:
- _ctest_glocal_planner_gtest_glocal_planner_test
edits:
- file: src/glocal_planner/src/enhanced_search.cpp
  anchor: |2
            if (linked) break;  // every longer stretch holds the pair too
  replacement: |2
            (void)linked;
