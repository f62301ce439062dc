rule: the forecast inserts won tasks as AgentCore does (cheapest place), not at the end
tests:
- _ctest_glocal_agent_gtest_glocal_agent_test
edits:
- file: src/glocal_agent/src/repair_forecast.cpp
  anchor: |2
        for (int task : (*won)[a]) route.take({task}, insertion);
  replacement: |2
        for (int task : (*won)[a]) route.take({task}, insertion == glocal::WonTaskInsertion::Cheapest ? glocal::WonTaskInsertion::Append : insertion);
