rule: the winner inserts a unit in its order
tests:
- _ctest_glocal_agent_gtest_glocal_agent_test
edits:
- file: src/glocal_agent/src/agent_core.cpp
  anchor: |2
          executor_.insertInOrder(unit);
  replacement: |2
          for (int u : unit) executor_.insertCheapest(u);
