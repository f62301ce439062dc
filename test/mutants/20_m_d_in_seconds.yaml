rule: m_D is converted from seconds to ticks
tests:
- _ctest_glocal_environment_gtest_glocal_environment_test
edits:
- file: src/glocal_environment/src/referee.cpp
  anchor: |2
        injector_.schedule(t, world_.remainingMakespan_s() / config_.tick_s);
  replacement: |2
        injector_.schedule(t, world_.remainingMakespan_s());
