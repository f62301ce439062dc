rule: a won task joins the winner's route at the next tick
tests:
- _ctest_glocal_agent_gtest_glocal_agent_test
edits:
- file: src/glocal_agent/src/route_executor.cpp
  anchor: |2
      if (unit.size() == 1) return insertCheapest(unit.front());
  replacement: |2
      if (unit.size() == 1) return;
