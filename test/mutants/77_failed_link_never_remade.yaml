rule: a link a failed negotiation left missing is negotiated again (roscpp never retries it)
tests:
- _ctest_glocal_system_tests_rostest_relink.test
edits:
- file: src/glocal_ros/src/link_watch.cpp
  anchor: |2
      const bool ok = self.execute("publisherUpdate", args, result);
  replacement: |2
      const bool ok = true;  // the missing links are not negotiated again
