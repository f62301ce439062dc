rule: 'a robot whose pose froze (fleet stand-in fault) publishes no more tf or odometry'
tests:
- _ctest_glocal_system_tests_rostest_fleet_sim.test
edits:
- file: src/glocal_fleet/src/fleet_sim_node.cpp
  anchor: |2
        if (sim_->poseFrozen(i)) continue;
  replacement: |2
        (void)0;
