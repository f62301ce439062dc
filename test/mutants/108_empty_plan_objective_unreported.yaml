rule: a plan with no task left still reports the objective of the drive to the depots
tests:
- _ctest_glocal_planner_gtest_glocal_planner_test
edits:
- file: src/glocal_planner/src/genetic_planner.cpp
  anchor: |2
      result.objective = result.best_initial_objective = evaluator.objective(Genes{});
  replacement: |2
      result.best_initial_objective = evaluator.objective(Genes{});
