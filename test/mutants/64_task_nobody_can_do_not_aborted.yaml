rule: a task no survivor can do ends the mission with the reason in the result
tests:
- _ctest_glocal_environment_gtest_glocal_environment_test
edits:
- file: src/glocal_environment/src/referee.cpp
  anchor: |2
        if (lone_ok && world_.othersCanTake(-1, {task})) continue;
  replacement: |2
        continue;
