rule: 'a robot stopped by an injected fault does not move again: its goals never end'
tests:
- _ctest_glocal_fleet_gtest_glocal_fleet_test
edits:
- file: src/glocal_fleet/src/fleet_sim.cpp
  anchor: |2
            r.stopped = true;
  replacement: |2
            r.stopped = false;
