rule: agent states are latched, so a respawned environment gets the states it lost while it was down
tests:
- glocal_fault_environment_crash_mid_route
edits:
- file: src/glocal_agent/src/agent_node.cpp
  anchor: |2
      state_pub_ = nh_.advertise<glocal_msgs::AgentState>("agent_state", n * 2, /*latch=*/true);
  replacement: |2
      state_pub_ = nh_.advertise<glocal_msgs::AgentState>("agent_state", n * 2);
