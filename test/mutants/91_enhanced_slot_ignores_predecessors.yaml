rule: enhanced insertion puts a task after its predecessors on the agent
tests:
- _ctest_glocal_planner_gtest_glocal_planner_test
edits:
- file: src/glocal_planner/src/enhanced_search.cpp
  anchor: |2
            if (r[i] == x) lo = std::max(lo, i + 1);
  replacement: |2
            if (r[i] == x) lo = std::max(lo, i * 0);
