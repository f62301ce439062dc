rule: the winner inserts a unit in its order
tests:
- _ctest_glocal_agent_gtest_glocal_agent_test
edits:
- file: src/glocal_agent/src/route_executor.cpp
  anchor: |2
      if (!unit.empty()) insertInOrder(unit);
  replacement: |2
      for (int u : unit) insertCheapest(u);
