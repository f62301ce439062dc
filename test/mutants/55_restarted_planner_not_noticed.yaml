rule: a re-plan requester notices the planner restarted and asks again
tests:
- glocal_fault_planner_crash_during_replan
- _ctest_glocal_agent_gtest_glocal_agent_test
edits:
- file: src/glocal_agent/src/plan_watch.cpp
  anchor: |2
      if (planner_starts_ != planner_starts_at_request_) return Outcome::PlannerRestarted;
  replacement: |2
      if (false) return Outcome::PlannerRestarted;
