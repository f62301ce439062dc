rule: agent states are latched, so a respawned environment gets the states it lost while it was down
tests:
- glocal_fault_environment_crash_mid_route
edits:
- file: src/glocal_agent/src/agent_node_outputs.cpp
  anchor: |2
          state_pub_(nh.advertise<glocal_msgs::AgentState>("agent_state", mission.agents.size() * 2, /*latch=*/true)),
  replacement: |2
          state_pub_(nh.advertise<glocal_msgs::AgentState>("agent_state", mission.agents.size() * 2)),
