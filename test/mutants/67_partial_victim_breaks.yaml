rule: a partial failure leaves the victim in the mission
tests:
- _ctest_glocal_environment_gtest_glocal_environment_test
- _ctest_glocal_sim_gtest_glocal_sim_test
edits:
- file: src/glocal_environment/src/referee.cpp
  anchor: |2
      world_.loseCapability(victim, capability);
  replacement: |2
      world_.loseCapability(victim, capability);
      world_.markBroken(victim);
