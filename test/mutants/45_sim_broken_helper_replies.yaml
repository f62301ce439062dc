rule: a broken agent does not reply to help requests (the agent session, in the node and the simulator)
tests:
- _ctest_glocal_agent_gtest_glocal_agent_test
- _ctest_glocal_sim_gtest_glocal_sim_test
- glocal_sim_matches_ros
edits:
- file: src/glocal_agent/src/agent_session.cpp
  anchor: |2
      if (left_ || core_->broken()) return std::nullopt;  // a broken agent does not communicate
  replacement: |2
      if (left_) return std::nullopt;
