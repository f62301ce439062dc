rule: 'latency: the re-plan''s cost in mission time counts against the planner'
tests:
- _ctest_glocal_agent_gtest_glocal_agent_test
edits:
- file: src/glocal_agent/src/repair_strategy.cpp
  anchor: |2
      return planner_factor_ * f.planner_s + replan_cost_s_ < f.local_s ? RepairDecision::Planner : RepairDecision::Local;
  replacement: |2
      return planner_factor_ * f.planner_s < f.local_s ? RepairDecision::Planner : RepairDecision::Local;
