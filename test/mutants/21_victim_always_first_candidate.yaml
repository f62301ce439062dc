rule: the victim is a random candidate
tests:
- _ctest_glocal_environment_gtest_glocal_environment_test
edits:
- file: src/glocal_environment/src/failure_injector.cpp
  anchor: |2
      return candidates[rng_.below(static_cast<std::uint32_t>(candidates.size()))];
    }

    std::pair<int, int> FailureInjector::injectPartial(const std::vector<std::pair<int, int>>& candidates) {
  replacement: |2
      return candidates.front();
    }

    std::pair<int, int> FailureInjector::injectPartial(const std::vector<std::pair<int, int>>& candidates) {
