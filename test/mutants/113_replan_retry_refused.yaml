rule: a retried re-plan request of the tick being computed is accepted again (and starts nothing new)
tests:
- rostest_planner_requests
edits:
- file: src/glocal_planner/src/planner_node.cpp
  anchor: |2
      const bool same = (request_ && request_->tick == req.tick) || static_cast<long long>(req.tick) <= last_served_tick_;
  replacement: |2
      const bool same = static_cast<long long>(req.tick) <= last_served_tick_;
