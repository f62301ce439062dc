rule: the adaptive forecast inserts the winners' tasks as the agents will (appended under the append ablation)
tests:
- _ctest_glocal_agent_gtest_glocal_agent_test
edits:
- file: src/glocal_agent/src/repair_forecast.cpp
  anchor: |2
        for (int task : (*won)[a]) route.take({task}, insertion);
  replacement: |2
        for (int task : (*won)[a]) route.take({task}, insertion == glocal::WonTaskInsertion::Append ? glocal::WonTaskInsertion::Cheapest : insertion);
