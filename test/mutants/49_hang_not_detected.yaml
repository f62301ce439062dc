rule: an agent silent for agent_timeout_s is declared failed (hang)
tests:
- glocal_fault_agent_hang_glocal
edits:
- file: src/glocal_environment/src/environment_node_faults.cpp
  anchor: |2
          } else if (silent > params_.agent_timeout_s) {
  replacement: |2
          } else if (false && silent > params_.agent_timeout_s) {
