rule: enhanced-mode insertion prices every agent's end slot (a slot priced once is one slot of one route, not the same place on another agent)
tests:
- _ctest_glocal_planner_gtest_glocal_planner_test
edits:
- file: src/glocal_planner/src/enhanced_search.cpp
  anchor: |2
        const int slot = k < r.size() ? r[k] : n_ + a;
  replacement: |2
        const int slot = k < r.size() ? r[k] : n_;
