rule: a re-plan is infeasible when no live agent has capability 0 (the first bit counts like any other)
tests:
- _ctest_glocal_core_gtest_glocal_core_test
edits:
- file: src/glocal_core/src/planning_problem.cpp
  anchor: |2
      CapabilityMask live = 0;
  replacement: |2
      CapabilityMask live = 1;
