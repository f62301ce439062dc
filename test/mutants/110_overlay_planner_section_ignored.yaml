rule: a run's params overlay changes the planner parameters its planner section names
tests:
- _ctest_glocal_planner_gtest_glocal_planner_test
edits:
- file: src/glocal_planner/src/ga_params.cpp
  anchor: |2
      if (!section.IsDefined() || section.IsNull()) return p;
  replacement: |2
      if (section.IsDefined()) return p;
