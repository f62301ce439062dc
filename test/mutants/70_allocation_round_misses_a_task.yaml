rule: 'approach agents: the round of tick 0 puts every task to the protocol'
tests:
- _ctest_glocal_environment_gtest_glocal_environment_test
- research__approach_agents__failure_kind_full
edits:
- file: src/glocal_environment/src/referee.cpp
  anchor: |2
      round_check_at_ = t + 1;
  replacement: |2
      if (!allocated_ && out.repair_tasks.size() > 1) out.repair_tasks.pop_back();
      round_check_at_ = t + 1;
