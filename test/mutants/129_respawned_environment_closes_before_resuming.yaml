rule: a respawned environment closes no tick before it has announced the last one again
tests:
- glocal_fault_environment_crash_mid_route
edits:
- file: src/glocal_environment/src/environment_node.cpp
  anchor: |2
      holding_ = journal_ && session_->ticking();
  replacement: ""
