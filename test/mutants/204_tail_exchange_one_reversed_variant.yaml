rule: a tail exchange tries both reversed variants from x, including a's tail reversed in front of b's task y (reached from no other task when y starts its route)
tests:
- _ctest_glocal_planner_gtest_glocal_planner_test
edits:
- file: src/glocal_planner/src/enhanced_tail_exchange.cpp
  anchor: |2
              tryExchange(s, a, i, b, j, true) || tryExchange(s, a, i - 1, b, j - 1, true)) {
  replacement: |2
              tryExchange(s, a, i, b, j, true)) {
