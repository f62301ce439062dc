rule: 'eq. 5: the failure tick is a uniform draw over the whole window'
tests:
- _ctest_glocal_environment_gtest_glocal_environment_test
edits:
- file: src/glocal_environment/src/failure_injector.cpp
  anchor: |2
      next_ = static_cast<std::uint32_t>(t_rp + rng_.between(lo, hi));
  replacement: |2
      next_ = static_cast<std::uint32_t>(t_rp + rng_.between(lo, std::min(lo, hi)));
