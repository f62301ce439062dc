rule: 'motion navigation: a goal under way when the route has nothing for the robot (a re-plan is pending) is cancelled on the action server'
tests:
- _ctest_glocal_system_tests_rostest_navigation__setting_replan.test
edits:
- file: src/glocal_agent/src/agent_node_navigation.cpp
  anchor: |2
        action_->cancelGoal();  // the route has nothing for it now (a re-plan is pending)
  replacement: |2
        (void)0;
