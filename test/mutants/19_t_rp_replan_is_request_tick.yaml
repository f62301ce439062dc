rule: after a global re-plan t_rp is the new plan's arrival, not its request
tests:
- _ctest_glocal_environment_gtest_glocal_environment_test
- mission_failures__approach_planner
edits:
- file: src/glocal_environment/src/referee.cpp
  anchor: |2
        injector_.schedule(t, world_.remainingMakespan_s() / config_.tick_s);
  replacement: |2
        injector_.schedule(out.replan_delivered ? replan_requested_tick_ : t, world_.remainingMakespan_s() / config_.tick_s);
