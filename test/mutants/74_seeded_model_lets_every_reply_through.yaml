rule: first_seeded keeps only the replies in by the first check that finds any
tests:
- _ctest_glocal_agent_gtest_glocal_agent_test
- _ctest_glocal_sim_gtest_glocal_sim_test
edits:
- file: src/glocal_agent/src/seeded_replies.cpp
  anchor: |2
        if (delay <= at) found.push_back(reply);
  replacement: |2
        (void)at;
        found.push_back(reply);
