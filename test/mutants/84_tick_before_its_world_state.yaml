rule: an agent runs tick t only from world state t - 1 (a tick that overtook it waits)
tests:
- _ctest_glocal_agent_gtest_glocal_agent_test
edits:
- file: src/glocal_agent/include/glocal_agent/agent_core.h
  anchor: |2
      return static_cast<long long>(tick) <= last_world_tick + 1;
  replacement: |2
      return static_cast<long long>(tick) <= last_world_tick + 2;
