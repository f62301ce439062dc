rule: 'a lock asked in the name of an agent not in the mission, or out of it, is refused and changes nothing'
tests:
- _ctest_glocal_environment_gtest_glocal_environment_test
edits:
- file: src/glocal_environment/src/environment_session.cpp
  anchor: |2
      if (finished_ || !mayLock(agent)) return out;  // refused: not granted, nothing changes
  replacement: |2
      if (finished_) return out;
