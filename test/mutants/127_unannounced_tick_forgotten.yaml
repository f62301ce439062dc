rule: a replay tells which closed tick was never announced, so its notices go out again
tests:
- _ctest_glocal_environment_gtest_glocal_environment_test
edits:
- file: src/glocal_environment/src/environment_session_replay.cpp
  anchor: |2
          out.unannounced = closeTick(now_s);
          taken = out.unannounced.has_value();
  replacement: |2
          taken = closeTick(now_s).has_value();
