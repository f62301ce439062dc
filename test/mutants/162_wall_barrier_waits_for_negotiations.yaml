rule: 'in wall time the clock does not wait for the negotiations the environment names'
tests:
- _ctest_glocal_clock_gtest_glocal_clock_test
edits:
- file: src/glocal_clock/src/tick_barrier.cpp
  anchor: |2
        if (holds_ == Holds::LeaderOnly) return closeIfDone();
  replacement: |2
        (void)holds_;
