#!/usr/bin/python3
"""rostest: a link whose negotiation failed is made anew (glocal_ros/link_watch.h).

This node is the environment of the clock's barrier (launched with that name) and refuses the
clock's first requestTopic for tick_report, as a publisher's XML-RPC server refused or reset under
load does; it reports READY for itself and the agents as LEAVING (an environment may speak for
agents that left), and the plan comes from a stand-in planner (test/scripts/stand_in.py).
roscpp never retries such a link: without the link watch the clock would never hear a READY
and tick 0 would never come.
"""
import sys
import threading
import time
import unittest

import rospy
import rostest
from rospy.impl import masterslave
from glocal_msgs.msg import Plan, Tick, TickReport

REFUSED = []  # (caller, topic) of each refused negotiation
_original_request_topic = masterslave.ROSHandler.requestTopic


def refusing_request_topic(self, caller_id, topic, protocols):
    if caller_id == "/clock" and topic.endswith("/tick_report") and not REFUSED:
        REFUSED.append((caller_id, topic))
        return [-1, "refused by relink_tester (a failed negotiation)", 0]
    return _original_request_topic(self, caller_id, topic, protocols)


masterslave.ROSHandler.requestTopic = refusing_request_topic


class Relink(unittest.TestCase):
    def test_failed_negotiation_is_retried(self):
        rospy.init_node("relink_tester")
        ticks = []
        cv = threading.Condition()

        def on_tick(msg):
            with cv:
                ticks.append(msg.tick)
                cv.notify_all()

        rospy.Subscriber("tick", Tick, on_tick, queue_size=10)
        reports = rospy.Publisher("tick_report", TickReport, queue_size=10)
        plan = rospy.Publisher("/stand_in/planner/plan", Plan, queue_size=1, latch=True)
        plan.publish(Plan(mission="two_agents", plan_id=0))
        check_s = rospy.get_param("relink_check_s")
        # Two checks find the link missing, then the clock subscribes anew: within 3 check periods.
        deadline = time.time() + 3 * check_s + 10.0
        while reports.get_num_connections() < 1 and time.time() < deadline:
            time.sleep(0.05)  # waiting for the clock's link (test only)
        self.assertEqual(len(REFUSED), 1, "the clock never tried to link: the test did not exercise a failed negotiation")
        self.assertGreater(reports.get_num_connections(), 0,
                           "the clock never linked again after its negotiation failed")
        reports.publish(TickReport(reporter="environment", tick=0, kind=TickReport.READY))
        for who in ("agent_0", "agent_1"):
            reports.publish(TickReport(reporter=who, tick=0, kind=TickReport.LEAVING))
        with cv:
            self.assertTrue(cv.wait_for(lambda: 0 in ticks, 10.0), "no tick 0 after every READY")


if __name__ == "__main__":
    rostest.rosrun("glocal_system_tests", "relink_tester", Relink, sys.argv)
