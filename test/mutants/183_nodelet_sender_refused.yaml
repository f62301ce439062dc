rule: a message from the agents' nodelet process is taken as its agents' (agents_manager), and only from it
tests:
- glocal_sim_matches_ros
edits:
- file: src/glocal_ros/include/glocal_ros/senders.h
  anchor: |2
        return manager_.empty() ? is(caller, agent + kAgentNodeSuffix) : caller == manager_;
  replacement: |2
        return is(caller, agent + kAgentNodeSuffix);
