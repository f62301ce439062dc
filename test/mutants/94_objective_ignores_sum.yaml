rule: the objective weighs the sum of the route times
tests:
- _ctest_glocal_planner_gtest_glocal_planner_test
edits:
- file: src/glocal_core/src/routes.cpp
  anchor: |2
      return problem.makespan_weight * makespan_s + problem.sum_weight * sum_s;
  replacement: |2
      return problem.makespan_weight * makespan_s + 0.0 * sum_s;
