rule: route time = travel + on-site work
tests:
- _ctest_glocal_core_gtest_glocal_core_test
- _ctest_glocal_planner_gtest_glocal_planner_test
edits:
- file: src/glocal_core/src/routes.cpp
  anchor: |2
        time += table.time(agent, at, t) + problem.tasks[t].duration_s;
  replacement: |2
        time += table.time(agent, at, t);
