rule: 'in wall time the clock paces ticks at tick_s / time_scale wall seconds'
tests:
- _ctest_glocal_system_tests_rostest_wall_time__approach_glocal.test
edits:
- file: src/glocal_clock/src/clock_node.cpp
  anchor: |2
      params_.max_rate_hz = params_.wall ? c.time_scale / c.tick_s : c.max_rate_hz;
  replacement: |2
      params_.max_rate_hz = c.max_rate_hz;
