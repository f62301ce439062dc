rule: a re-plan request that failed or whose plan never came is sent again (bounded)
tests:
- _ctest_glocal_core_gtest_glocal_core_test
- glocal_fault_planner_crash_during_replan
edits:
- file: src/glocal_core/src/replan_retry.cpp
  anchor: |2
        if (attempt >= policy.retries || !port.pause(pause_s)) return out;
  replacement: |2
        if (true || !port.pause(pause_s)) return out;
