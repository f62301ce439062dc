rule: approach agents never calls the planner, not even after a failed round
tests:
- _ctest_glocal_agent_gtest_glocal_agent_test
edits:
- file: src/glocal_agent/src/negotiator.cpp
  anchor: |2
      if (!summary.failed.empty() && config_.planner_fallback && !replies_.stopped()) callPlanner(job.tick, summary);
  replacement: |2
      if (!summary.failed.empty() && !replies_.stopped()) callPlanner(job.tick, summary);
