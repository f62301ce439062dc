rule: a respawned planner serves a retried request from the latest world state
tests:
- glocal_fault_planner_crash_during_replan
edits:
- file: src/glocal_planner/src/planner_node.cpp
  anchor: |2
      if (latest_world_->tick >= r.tick + 1) planFrom(*latest_world_);
  replacement: |2
      if (false) planFrom(*latest_world_);
