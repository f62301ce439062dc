rule: the precedence checker reports a pair or a pin whose task is in no route
tests:
- _ctest_glocal_core_gtest_glocal_core_test
edits:
- file: src/glocal_core/src/precedence.cpp
  anchor: |2
      std::vector<std::pair<int, int>> where(problem.tasks.size(), {-1, -1});  // (agent, position)
  replacement: |2
      std::vector<std::pair<int, int>> where(problem.tasks.size(), {0, -1});  // (agent, position)
