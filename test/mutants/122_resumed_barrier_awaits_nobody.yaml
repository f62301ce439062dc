rule: a respawned clock still waits for the agents the environment's notice reached
tests:
- _ctest_glocal_clock_gtest_glocal_clock_test
- glocal_fault_clock_crash_during_negotiation
edits:
- file: src/glocal_clock/src/tick_barrier.cpp
  anchor: |2
      return report(leader_, tick, false, awaited);
  replacement: |2
      (void)awaited;
      return report(leader_, tick, false, {});
