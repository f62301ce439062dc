rule: a respawned environment closes no tick before it has announced the last one again
tests:
- glocal_fault_environment_crash_mid_route
- glocal_fault_environment_crash_during_replan
- glocal_fault_environment_crash_during_negotiation
edits:
- file: src/glocal_environment/src/environment_node.cpp
  anchor: |2
      holding_ = journal_ && session_->ticking();
  replacement: ""
