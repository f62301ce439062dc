rule: the environment tells the clock a dead agent left the barrier (an agent that dies in a tick with a notice is awaited)
tests:
- glocal_fault_negotiator_crash_mid_negotiation
- glocal_fault_helper_crash_before_reply
edits:
- file: src/glocal_environment/src/environment_node_faults.cpp
  anchor: |2
      publishReport(name, tick, glocal_msgs::TickReport::LEAVING);
  replacement: ""
