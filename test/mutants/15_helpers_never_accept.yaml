rule: 'local repair really repairs: the GLocal failure rostests expect every failure repaired by the agents'
tests:
- mission_failures__approach_glocal
edits:
- file: src/glocal_agent/src/agent_node_port.cpp
  anchor: |2
      const bool accepted = w >= 0 &&
  replacement: |2
      const bool accepted = false && w >= 0 &&
