rule: a failure whose round called the planner is a planner repair
tests:
- _ctest_glocal_environment_gtest_glocal_environment_test
- mission_failures__approach_planner
edits:
- file: src/glocal_environment/src/referee.cpp
  anchor: |2
        if (open_failure_) result_.failures[*open_failure_].repaired_by = "planner";
  replacement: ""
