rule: a broken agent does not reply to help requests (simulator)
tests:
- _ctest_glocal_sim_gtest_glocal_sim_test
- glocal_sim_matches_ros
edits:
- file: src/glocal_sim/src/simulator.cpp
  anchor: |2
          if (static_cast<int>(a) == self_ || helper.broken()) continue;
  replacement: |2
          if (static_cast<int>(a) == self_) continue;
