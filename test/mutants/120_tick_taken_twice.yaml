rule: an agent takes each tick once, so a respawned clock sending the current tick again moves nobody twice
tests:
- _ctest_glocal_agent_gtest_glocal_agent_test
- glocal_fault_clock_crash_mid_route
edits:
- file: src/glocal_agent/src/agent_session.cpp
  anchor: |2
      if (static_cast<long long>(t) <= last_tick_) return;
  replacement: ""
