rule: RViz marks every failed agent (a red cross over its grey body)
tests:
- _ctest_glocal_viz_gtest_glocal_viz_test
- _ctest_glocal_system_tests_rostest_viz.test
edits:
- file: src/glocal_viz/src/mission_view.cpp
  anchor: |2
        if (failed) {
          MarkerSpec cross;
  replacement: |2
        if (false && failed) {
          MarkerSpec cross;
