rule: an agent hanging in notify_failure stops neither the environment nor its stall watchdog
tests:
- glocal_environment_watchdog
edits:
- file: src/glocal_environment/src/environment_node.cpp
  anchor: |2
      ros::NodeHandle watch = watchdog_queue_.handle(nh_);
  replacement: |2
      ros::NodeHandle watch(nh_);
- file: src/glocal_environment/src/environment_node.cpp
  anchor: |2
      notifier_->push(std::move(out));
  replacement: |2
      announce(out);
