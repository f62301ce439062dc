rule: the environment's report names the agents it told of a notice, so the clock waits for their negotiations
tests:
- _ctest_glocal_system_tests_rostest_local_repair.test
edits:
- file: src/glocal_environment/src/environment_node_faults.cpp
  anchor: |2
      publishReport(kEnvironment, out.tick, glocal_msgs::TickReport::UPDATE, told);
  replacement: |2
      publishReport(kEnvironment, out.tick, glocal_msgs::TickReport::UPDATE);
