rule: at most one firing of a shared timer's member waits on its queue, as with a roscpp timer (an agent that fell behind gets no burst of heartbeats, resends and keyframe requests)
tests:
- _ctest_glocal_ros_rostest_test_shared_timers.test
edits:
- file: src/glocal_ros/src/shared_timers.cpp
  anchor: |2
            if (!m->posted.exchange(true)) m->queue->addCallback(boost::make_shared<Firing>(m, m->generation.load()), id);
  replacement: |2
            m->queue->addCallback(boost::make_shared<Firing>(m, m->generation.load()), id);
