rule: 'a new move_base goal preempts the one the robot drove to'
tests:
- _ctest_glocal_system_tests_rostest_fleet_sim.test
edits:
- file: src/glocal_fleet/src/fleet_sim_node.cpp
  anchor: |2
        if (active_[robot]) active_[robot]->setCanceled(move_base_msgs::MoveBaseResult(), "preempted by a new goal");
  replacement: |2
        (void)0;
