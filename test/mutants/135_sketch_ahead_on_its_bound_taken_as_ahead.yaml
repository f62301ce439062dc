rule: a sketched child ahead of an individual only on its bound is written and compared exactly
tests:
- _ctest_glocal_planner_gtest_glocal_planner_test
edits:
- file: src/glocal_planner/src/genetic_planner.cpp
  anchor: |2
            if (!by_value) return false;
            settle(v[a]);
  replacement: |2
            return by_value;
