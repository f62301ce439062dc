rule: the forecast inserts won tasks as AgentCore does (cheapest place), not at the end
tests:
- _ctest_glocal_agent_gtest_glocal_agent_test
edits:
- file: src/glocal_agent/src/repair_forecast.cpp
  anchor: |2
            route.insertCheapest(task);
  replacement: |2
            route.append({task});
