rule: an agent that follows world updates takes the positions of the agents that only moved (utility 1/d reads them)
tests:
- _ctest_glocal_agent_gtest_glocal_agent_messages_test
- glocal_sim_matches_ros
edits:
- file: src/glocal_agent/src/agent_messages.cpp
  anchor: |2
      for (const auto& [a, position] : d.progressed) world.positions[a] = position;
  replacement: |2
      for (const auto& [a, position] : d.progressed) (void)a, (void)position;
