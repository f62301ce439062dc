rule: the barrier state a respawned clock resumes from no longer awaits an agent that left
tests:
- _ctest_glocal_environment_gtest_glocal_environment_test
edits:
- file: src/glocal_environment/src/environment_session.cpp
  anchor: |2
        awaited.erase(std::remove(awaited.begin(), awaited.end(), mission_.agents[agent].name), awaited.end());
  replacement: |2
        (void)awaited;
