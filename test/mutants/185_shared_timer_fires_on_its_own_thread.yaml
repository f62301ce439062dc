rule: a shared timer runs each member's callback on the member's own callback queue, so a hung agent's queue misses its heartbeats (not on the timers' thread)
tests:
- _ctest_glocal_ros_rostest_test_shared_timers.test
edits:
- file: src/glocal_ros/src/shared_timers.cpp
  anchor: |2
            if (!m->posted.exchange(true)) m->queue->addCallback(boost::make_shared<Firing>(m, m->generation.load()), id);
  replacement: |2
            m->fn();
