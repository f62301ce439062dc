rule: 'approach adaptive: a Planner decision skips the negotiation and calls the planner at once'
tests:
- _ctest_glocal_agent_gtest_glocal_agent_test
- _ctest_glocal_sim_gtest_glocal_sim_test
edits:
- file: src/glocal_agent/src/negotiator.cpp
  anchor: |2
      if (port_.decideRepair(job) == RepairDecision::Planner) {
  replacement: |2
      if (false && port_.decideRepair(job) == RepairDecision::Planner) {
