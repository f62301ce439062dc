rule: the clock advances only when the environment and every agent it named reported
tests:
- _ctest_glocal_clock_gtest_glocal_clock_test
edits:
- file: src/glocal_clock/src/tick_barrier.cpp
  anchor: |2
      if (!leader_done_ || !std::includes(done_.begin(), done_.end(), awaited_.begin(), awaited_.end())) {
  replacement: |2
      if (!leader_done_ || done_.size() + 1 < awaited_.size()) {
