rule: 'failure notices leave the spinner thread: the lock services answer while an agent hangs'
tests:
- glocal_environment_watchdog
edits:
- file: src/glocal_environment/src/environment_node.cpp
  anchor: |2
      notifier_->push(std::move(out));
  replacement: |2
      announce(out);
