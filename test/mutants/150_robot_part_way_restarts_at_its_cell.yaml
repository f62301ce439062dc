rule: 'a robot part-way along a move goes on from the move''s two ends, not back to its cell''s centre'
tests:
- _ctest_glocal_core_gtest_glocal_core_test
edits:
- file: src/glocal_core/src/grid_travel.cpp
  anchor: |2
      if (!anchors.empty()) return anchors;
  replacement: |2
      anchors.clear();
