rule: 'the forecast counts the agents failed so far (fully or partly), the victim included'
tests:
- _ctest_glocal_agent_gtest_glocal_agent_test
edits:
- file: src/glocal_agent/src/repair_forecast.cpp
  anchor: |2
        f.failures_so_far += world.broken[a] || world.lost[a] != 0 || static_cast<int>(a) == failed_agent;
  replacement: |2
        f.failures_so_far += static_cast<int>(a) == failed_agent;
