rule: destroying a member of a shared timer waits for its running firing (the agent's callback must not outlive the agent)
tests:
- _ctest_glocal_ros_rostest_test_shared_timers.test
edits:
- file: src/glocal_ros/src/shared_timers.cpp
  anchor: |2
        std::lock_guard<std::mutex> wait(member_->running);  // the one running, if any
  replacement: |2
        (void)member_->running;
