rule: every mutation keeps each task with a capable agent (insert)
tests:
- _ctest_glocal_planner_gtest_glocal_planner_test
edits:
- file: src/glocal_planner/src/mutations.cpp
  anchor: |2
        if (!capable(codec_.agentOf(genes[starts[destination]]), genes[from])) continue;
  replacement: ""
