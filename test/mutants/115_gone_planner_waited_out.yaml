rule: an agent waiting for its re-plan asks again as soon as it sees the planner gone, not after the timeout
tests:
- _ctest_glocal_agent_gtest_glocal_agent_test
edits:
- file: src/glocal_agent/src/plan_watch.cpp
  anchor: |2
        if (!up && !settled(tick)) return Outcome::PlannerGone;
  replacement: |2
        (void)up;
