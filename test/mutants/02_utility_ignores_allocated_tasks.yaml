rule: 'eqs. 2-3: d is the distance to the agent or to the closest of its allocated tasks'
tests:
- _ctest_glocal_agent_gtest_glocal_agent_test
edits:
- file: src/glocal_agent/src/willingness.cpp
  anchor: |2
      for (const auto& p : allocated) d = std::min(d, glocal::travelDistance(map, p, task));
  replacement: |2
      (void)allocated;
