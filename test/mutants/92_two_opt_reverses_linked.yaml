rule: enhanced 2-opt never reverses a stretch holding two linked tasks
tests:
- _ctest_glocal_planner_gtest_glocal_planner_test
edits:
- file: src/glocal_planner/src/enhanced_two_opt.cpp
  anchor: |2
      if (!linked_route_) return true;
  replacement: |2
      if (!linked_route_ || r.size() > 0) return true;
