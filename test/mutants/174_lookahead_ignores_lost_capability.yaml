rule: 'replan_strategy lookahead: a partial failure is predicted with the victim without the capability it lost'
tests:
- _ctest_glocal_agent_gtest_glocal_agent_test
edits:
- file: src/glocal_agent/src/planner_lookahead.cpp
  anchor: |2
        progress.agents[failed_agent].lost |= glocal::CapabilityMask{1} << lost_capability;
  replacement: |2
        (void)lost_capability;
