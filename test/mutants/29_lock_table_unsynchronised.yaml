rule: locks stay exclusive whatever threads call them
tests:
- _ctest_glocal_environment_gtest_glocal_environment_test
edits:
- file: src/glocal_environment/src/lock_table.cpp
  anchor: |2
      std::lock_guard<std::mutex> lock(mutex_);
      auto [it, inserted] = tasks_.emplace(task, agent);
  replacement: |2
      auto [it, inserted] = tasks_.emplace(task, agent);
