rule: an agent hanging in notify_failure stops neither the environment nor its stall watchdog
tests:
- glocal_environment_watchdog
edits:
- file: src/glocal_environment/src/environment_node.cpp
  anchor: |2
      watch.setCallbackQueue(&watchdog_queue_);
  replacement: ""
- file: src/glocal_environment/src/environment_node.cpp
  anchor: |2
      notifier_->push(std::move(*out));
  replacement: |2
      announce(*out);
