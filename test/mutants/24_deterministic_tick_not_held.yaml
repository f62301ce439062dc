rule: 'deterministic model: the tick a re-plan is due at is not closed before the plan arrives'
tests:
- _ctest_glocal_environment_gtest_glocal_environment_test
- glocal_sim_matches_ros
edits:
- file: src/glocal_environment/src/referee.cpp
  anchor: |2
      if (replan_pending_ && !replan_effective_ && timing_.mustWaitForPlan(current_tick_, replan_requested_tick_)) {
  replacement: |2
      if (false && replan_pending_ && !replan_effective_ && timing_.mustWaitForPlan(current_tick_, replan_requested_tick_)) {
