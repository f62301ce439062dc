rule: 'agent/strategy_lookahead_share: the prediction runs that share of the planner generations'
tests:
- _ctest_glocal_agent_gtest_glocal_agent_test
edits:
- file: src/glocal_agent/src/planner_lookahead.cpp
  anchor: |2
      ga_.generations = std::max(1, static_cast<int>(std::lround(share * ga_.generations)));
  replacement: |2
      (void)share;
