rule: a unit's task goes before the next of its tasks already in the route
tests:
- _ctest_glocal_agent_gtest_glocal_agent_test
edits:
- file: src/glocal_agent/src/route_executor.cpp
  anchor: |2
        const std::size_t at = cheapestPosition(first, tasks[i], std::max(first, last));
  replacement: |2
        const std::size_t at = cheapestPosition(first, tasks[i], route_.size() + 0 * last);
