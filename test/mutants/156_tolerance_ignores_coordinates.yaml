rule: 'whether a point lies on a move allows for rounding that grows with its coordinates (a map far from the origin)'
tests:
- _ctest_glocal_core_gtest_glocal_core_test
edits:
- file: src/glocal_core/src/grid_travel.cpp
  anchor: |2
      return 1e-9 * map_.resolution +
             16.0 * std::numeric_limits<double>::epsilon() * std::max(std::abs(p.x), std::abs(p.y));
  replacement: |2
      (void)p;
      return 1e-9 * map_.resolution;
