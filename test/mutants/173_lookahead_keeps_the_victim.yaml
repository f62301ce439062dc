rule: 'replan_strategy lookahead: the planner is predicted for the team the failure leaves (the victim of a full failure is out)'
tests:
- _ctest_glocal_agent_gtest_glocal_agent_test
edits:
- file: src/glocal_agent/src/planner_lookahead.cpp
  anchor: |2
        progress.agents[failed_agent].broken = true;
  replacement: |2
        (void)0;
