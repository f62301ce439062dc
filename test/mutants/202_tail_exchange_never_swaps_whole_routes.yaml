rule: the exchanges no neighbour list reaches (whole routes swapped between agents, a tail handed to an idle agent) are tried
tests:
- _ctest_glocal_planner_gtest_glocal_planner_test
edits:
- file: src/glocal_planner/src/enhanced_tail_exchange.cpp
  anchor: |2
      return exchangeNear(s, top_[0]) || exchangeWhole(s, top_[0]);
  replacement: |2
      return exchangeNear(s, top_[0]);
