#!/usr/bin/python3
"""rostest: the clock node's barrier, driven by a test that plays every participant."""
import sys
import threading
import time
import unittest

import rospy
import rostest
from glocal_msgs.msg import Plan, Tick, TickReport
from rosgraph_msgs.msg import Clock


class ClockBarrier(unittest.TestCase):
    def setUp(self):
        rospy.init_node("clock_tester")
        self.ticks = []
        self.clock = None
        self.cv = threading.Condition()
        rospy.Subscriber("tick", Tick, self.on_tick, queue_size=100)
        rospy.Subscriber("/clock", Clock, self.on_clock, queue_size=100)
        # Each participant's reports go out from its stand-in node (test/scripts/stand_in.py): the
        # clock takes a report only from its reporter's node, the plan only from the planner's.
        self.reports = {who: rospy.Publisher("/stand_in/%s/tick_report" % who, TickReport, queue_size=100)
                        for who in ("agent_0", "agent_1", "environment")}
        self.plan = rospy.Publisher("/stand_in/planner/plan", Plan, queue_size=1, latch=True)
        self.clock_reports = rospy.Subscriber("tick_report", TickReport, lambda msg: None)
        deadline = time.time() + 20
        while time.time() < deadline and not (all(p.get_num_connections() for p in self.reports.values())
                                              and self.plan.get_num_connections()
                                              and self.clock_reports.get_num_connections() >= 3):
            time.sleep(0.05)  # waiting for the stand-ins and the clock to connect (test set-up only)
        self.assertTrue(all(p.get_num_connections() for p in self.reports.values()), "a stand-in did not subscribe")
        time.sleep(1.0)  # the clock's own links to the stand-ins (no way to ask it; set-up only)

    def on_tick(self, msg):
        with self.cv:
            self.ticks.append(msg.tick)
            self.cv.notify_all()

    def on_clock(self, msg):
        self.clock = msg.clock.to_sec()

    def report(self, who, tick, kind=TickReport.UPDATE, awaited=()):
        self.reports[who].publish(TickReport(reporter=who, tick=tick, kind=kind, awaited=list(awaited)))
        time.sleep(0.05)  # through another node: keep the order the test means

    def wait_tick(self, n, timeout=10.0):
        with self.cv:
            return self.cv.wait_for(lambda: n in self.ticks, timeout)

    def test_barrier(self):
        for who in ("agent_0", "agent_1"):
            self.report(who, 0, TickReport.READY)
        self.assertFalse(self.wait_tick(0, 1.0), "ticked before the plan and every READY")
        self.plan.publish(Plan(mission="two_agents", plan_id=0))
        self.assertFalse(self.wait_tick(0, 1.0), "ticked before the environment was READY")
        self.report("environment", 0, TickReport.READY)
        self.assertTrue(self.wait_tick(0), "no tick 0 after plan and READY")

        # Both agents were told of a failure in tick 0; agent_1 is negotiating: it has not
        # reported tick 0, so the clock must hold.
        self.report("environment", 0, awaited=["agent_0", "agent_1"])
        self.report("agent_0", 0)
        self.report("agent_0", 0)
        self.report("agent_1", 7)  # a report for another tick does not count
        self.assertFalse(self.wait_tick(1, 2.0), "clock advanced during a negotiation")
        self.report("agent_1", 0)
        self.assertTrue(self.wait_tick(1), "no tick 1 after the last report")
        time.sleep(0.2)
        self.assertAlmostEqual(self.clock, 1.0 * rospy.get_param("tick_s"))

        # A tick without a notice: the environment's report alone closes it.
        self.report("environment", 1)
        self.assertTrue(self.wait_tick(2), "a tick without a notice waited for the agents")

        # agent_1 breaks during tick 2 and leaves: from then on nobody waits for it.
        self.report("agent_0", 2)
        self.report("environment", 2, awaited=["agent_0", "agent_1"])
        self.assertFalse(self.wait_tick(3, 1.0), "advanced without agent_1's report")
        self.report("agent_1", 2, TickReport.LEAVING)
        self.assertTrue(self.wait_tick(3))
        self.report("agent_0", 3)
        self.report("environment", 3, awaited=["agent_0", "agent_1"])
        self.assertTrue(self.wait_tick(4), "still waiting for a participant that left")
        self.assertEqual(self.ticks, [0, 1, 2, 3, 4])


if __name__ == "__main__":
    rostest.rosrun("glocal_system_tests", "clock_tester", ClockBarrier, sys.argv)
