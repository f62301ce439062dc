rule: a re-plan requester notices the planner restarted and asks again
tests:
- glocal_fault_planner_crash_during_replan
edits:
- file: src/glocal_agent/src/agent_node_port.cpp
  anchor: |2
        if (planner_starts_ != planner_starts_at_request_) {
  replacement: |2
        if (false) {
