rule: after a local repair t_rp = t_f + local_repair_ticks
tests:
- _ctest_glocal_environment_gtest_glocal_environment_test
- mission_failures__approach_glocal
edits:
- file: src/glocal_environment/src/referee.cpp
  anchor: |2
          reschedule_at_ = wall_ ? t : f.tick + static_cast<std::uint32_t>(config_.local_repair_ticks);
  replacement: |2
          reschedule_at_ = wall_ ? t : f.tick;
