rule: a tail exchange also tries the heads exchanged reversed (x joined to y with both stretches turned)
tests:
- _ctest_glocal_planner_gtest_glocal_planner_test
edits:
- file: src/glocal_planner/src/enhanced_tail_exchange.cpp
  anchor: |2
              tryExchange(s, a, i, b, j, true) || tryExchange(s, a, i - 1, b, j - 1, true)) {
  replacement: |2
              false) {
