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
      {
        std::lock_guard<std::mutex> lock(notify_mutex_);
        to_announce_.push_back(std::move(*out));
      }
      notify_cv_.notify_one();
  replacement: |2
      announce(*out);
