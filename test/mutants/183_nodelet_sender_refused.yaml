rule: a message from the agents' nodelet process is taken as its agents' (agents_manager)
tests:
- glocal_sim_matches_ros
edits:
- file: src/glocal_ros/include/glocal_ros/senders.h
  anchor: |2
        return !agent.empty() && (is(caller, agent + kAgentNodeSuffix) || (!manager_.empty() && caller == manager_));
  replacement: |2
        return !agent.empty() && is(caller, agent + kAgentNodeSuffix);
