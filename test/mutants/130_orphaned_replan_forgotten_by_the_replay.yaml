rule: a re-plan whose requester died, still unserved when the environment died, is followed up again after the replay
tests:
- _ctest_glocal_environment_gtest_glocal_environment_test
edits:
- file: src/glocal_environment/src/environment_session_replay.cpp
  anchor: |2
          if (left && left->orphaned_replan) out.orphaned_replan = left->orphaned_replan;
  replacement: ""
