rule: 'replan_strategy lookahead: the decision uses the predicted plan, not the even-spread estimate'
tests:
- _ctest_glocal_agent_gtest_glocal_agent_test
edits:
- file: src/glocal_agent/src/repair_strategy.cpp
  anchor: |2
        f.planner_s =
            lookahead->makespanAfter(mission, world, victim_stays ? -1 : failed_agent, lost_capability, next_plan_id);
  replacement: |2
        (void)lookahead, (void)next_plan_id;
