rule: 'approach agents: eq. 5''s first t_rp is the tick the allocation is in place, not tick 0'
tests:
- _ctest_glocal_environment_gtest_glocal_environment_test
- research__approach_agents__failure_kind_full
edits:
- file: src/glocal_environment/src/referee.cpp
  anchor: |2
        reschedule_at_.reset();
        round_check_at_ = 0;
  replacement: |2
        round_check_at_ = 0;
