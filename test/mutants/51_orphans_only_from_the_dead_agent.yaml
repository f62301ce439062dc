rule: every unfinished task nobody holds is repaired with a real fault, not only the dead agent's last allocation
tests:
- _ctest_glocal_environment_gtest_glocal_environment_test
edits:
- file: src/glocal_environment/src/referee.cpp
  anchor: |2
      for (std::size_t task = 0; task < mission_.tasks.size(); ++task) add(static_cast<int>(task));
  replacement: ""
