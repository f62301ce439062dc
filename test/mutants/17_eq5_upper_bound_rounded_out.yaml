rule: 'eq. 5: the window ends at floor(0.8 m_D)'
tests:
- _ctest_glocal_environment_gtest_glocal_environment_test
edits:
- file: src/glocal_environment/src/failure_injector.cpp
  anchor: |2
      const auto hi = std::max(lo, static_cast<long long>(std::floor(high_ * m_d_ticks)));
  replacement: |2
      const auto hi = std::max(lo, static_cast<long long>(std::ceil(high_ * m_d_ticks)));
