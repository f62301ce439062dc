rule: first_seeded filters the negotiator's own reply like the others (the outcome does not depend on who won the lock)
tests:
- _ctest_glocal_agent_gtest_glocal_agent_test
- glocal_sim_matches_ros
edits:
- file: src/glocal_agent/src/negotiator.cpp
  anchor: |2
        candidates = firstSeededReplies(candidates, config_.seed, job.tick, task, config_.seeded_reply_delay_s,
                                        config_.seeded_check_s);
  replacement: |2
        candidates.pop_back();
        candidates = firstSeededReplies(candidates, config_.seed, job.tick, task, config_.seeded_reply_delay_s,
                                        config_.seeded_check_s);
        candidates.push_back(own);
