rule: 'on a map every point of a mission stands at its cell''s centre'
tests:
- _ctest_glocal_core_gtest_glocal_core_test
edits:
- file: src/glocal_core/src/mission_io.cpp
  anchor: |2
      if (m.map) snapToMap(m);
  replacement: |2
      (void)snapToMap;
