rule: a participant reported gone leaves the barrier whatever tick the report names
tests:
- _ctest_glocal_clock_gtest_glocal_clock_test
edits:
- file: src/glocal_clock/src/tick_barrier.cpp
  anchor: |2
      if (leaving) {
  replacement: |2
      if (leaving && tick == tick_) {
