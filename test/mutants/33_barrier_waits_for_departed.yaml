rule: a participant that left is no longer awaited
tests:
- _ctest_glocal_clock_gtest_glocal_clock_test
edits:
- file: src/glocal_clock/src/tick_barrier.cpp
  anchor: |2
        awaited_.erase(participant);
  replacement: ""
