#!/usr/bin/python3
"""rostest: clock/max_rate_hz caps the tick rate even when every participant answers at once.

The test plays every participant of the two-agent mission and reports each tick the moment it
arrives, so without the cap the clock would tick as fast as messages travel (well over 100
ticks/s). With max_rate_hz = R, N consecutive ticks need at least (N - 1) / R wall seconds.
Private param: max_rate_hz (float, the value the launch file set).
"""
import sys
import threading
import time
import unittest

import rospy
import rostest
from glocal_msgs.msg import Plan, Tick, TickReport

PARTICIPANTS = ("agent_0", "agent_1", "environment")
TICKS = 21


class ClockRate(unittest.TestCase):
    def setUp(self):
        rospy.init_node("clock_rate_tester")
        self.arrivals = {}
        self.done = threading.Event()
        # Through the stand-ins (test/scripts/stand_in.py): the clock takes a report only from its
        # reporter's node, the plan only from the planner's.
        self.reports = {who: rospy.Publisher("/stand_in/%s/tick_report" % who, TickReport, queue_size=100)
                        for who in PARTICIPANTS}
        self.plan = rospy.Publisher("/stand_in/planner/plan", Plan, queue_size=1, latch=True)
        rospy.Subscriber("tick", Tick, self.on_tick, queue_size=100)
        watch = rospy.Subscriber("tick_report", TickReport, lambda msg: None)
        deadline = time.time() + 20
        while time.time() < deadline and not (all(p.get_num_connections() for p in self.reports.values())
                                              and self.plan.get_num_connections() and watch.get_num_connections() >= 3):
            time.sleep(0.05)  # waiting for the stand-ins and the clock to connect (test set-up only)
        self.assertTrue(all(p.get_num_connections() for p in self.reports.values()), "a stand-in did not subscribe")
        time.sleep(1.0)  # the clock's own links to the stand-ins (no way to ask it; set-up only)

    def on_tick(self, msg):
        if msg.tick in self.arrivals:
            return
        self.arrivals[msg.tick] = time.monotonic()
        if msg.tick + 1 >= TICKS:
            self.done.set()
            return
        for who in PARTICIPANTS:  # everybody done with the tick at once
            self.reports[who].publish(TickReport(reporter=who, tick=msg.tick, kind=TickReport.UPDATE))

    def test_rate_is_capped(self):
        rate = rospy.get_param("~max_rate_hz")
        for who in PARTICIPANTS:
            self.reports[who].publish(TickReport(reporter=who, tick=0, kind=TickReport.READY))
        self.plan.publish(Plan(mission="two_agents", plan_id=0))
        self.assertTrue(self.done.wait(60), "only ticks %s arrived" % sorted(self.arrivals))
        span = self.arrivals[TICKS - 1] - self.arrivals[0]
        floor = (TICKS - 1) / rate
        # 5 % below the floor for timer granularity; an uncapped clock is ~100x faster.
        self.assertGreaterEqual(span, 0.95 * floor, "%d ticks in %.3f s: faster than %.1f ticks/s" % (TICKS, span, rate))


if __name__ == "__main__":
    rostest.rosrun("glocal_system_tests", "clock_rate_tester", ClockRate, sys.argv)
