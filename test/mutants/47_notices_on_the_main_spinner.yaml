rule: 'failure notices leave the spinner thread: the lock services answer while an agent hangs'
tests:
- glocal_environment_watchdog
edits:
- file: src/glocal_environment/src/environment_node.cpp
  anchor: |2
      {
        std::lock_guard<std::mutex> lock(notify_mutex_);
        to_announce_.push_back(std::move(*out));
      }
      notify_cv_.notify_one();
  replacement: |2
      announce(*out);
