rule: agents as nodelets link each topic once for their process; readiness counts that one node, not one per agent
tests:
- glocal_sim_matches_ros
edits:
- file: src/glocal_ros/include/glocal_ros/senders.h
  anchor: |2
      std::size_t agentNodes(std::size_t live) const { return manager_.empty() ? live : (live > 0 ? 1 : 0); }
  replacement: |2
      std::size_t agentNodes(std::size_t live) const { return live; }
