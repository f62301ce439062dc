rule: a tail exchange moves only tasks the receiving agent can do (capability, pin) and that have no pairs
tests:
- _ctest_glocal_planner_gtest_glocal_planner_test
edits:
- file: src/glocal_planner/src/enhanced_tail_exchange.cpp
  anchor: |2
        if (!relatives_[t].empty() || !canTake(c, groups_.group_of[t])) return false;
  replacement: |2
        if (!relatives_[t].empty()) return false;
