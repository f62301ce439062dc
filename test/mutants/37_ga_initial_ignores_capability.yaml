rule: the initial population is feasible
tests:
- _ctest_glocal_planner_gtest_glocal_planner_test
edits:
- file: src/glocal_planner/src/random_chromosomes.cpp
  anchor: |2
          if (glocal::canDo(problem.agents[a].capabilities, c)) capable_[c].push_back(static_cast<int>(a));
  replacement: |2
          capable_[c].push_back(static_cast<int>(a));
