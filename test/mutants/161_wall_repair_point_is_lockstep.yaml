rule: 'in wall time a local repair''s t_rp is the tick its round was found over, not t_f + local_repair_ticks'
tests:
- _ctest_glocal_environment_gtest_glocal_environment_test
edits:
- file: src/glocal_environment/src/referee.cpp
  anchor: |2
          reschedule_at_ = wall_ ? t : f.tick + static_cast<std::uint32_t>(config_.local_repair_ticks);
  replacement: |2
          reschedule_at_ = f.tick + static_cast<std::uint32_t>(config_.local_repair_ticks);
