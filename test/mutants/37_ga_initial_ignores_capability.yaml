rule: the initial population is feasible
tests:
- _ctest_glocal_planner_gtest_glocal_planner_test
edits:
- file: src/glocal_planner/src/mutations.cpp
  anchor: |2
          if (glocal::canDo(problem.agents[a].capabilities, problem.tasks[t].capability)) capable.push_back(a);
  replacement: |2
          capable.push_back(a);
