rule: only a failed negotiation calls the planner
tests:
- _ctest_glocal_agent_gtest_glocal_agent_test
- mission_failures__approach_glocal
edits:
- file: src/glocal_agent/src/negotiator.cpp
  anchor: |2
      if (!summary.failed.empty() && config_.planner_fallback && !replies_.stopped()) callPlanner(job.tick, summary);
  replacement: |2
      if (config_.planner_fallback && !replies_.stopped()) callPlanner(job.tick, summary);
