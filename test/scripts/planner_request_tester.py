#!/usr/bin/python3
"""rostest: the planner's re-plan requests (planner_requests.test). A retry of the request being
computed (its requester lost sight of the planner, or the environment took over) is accepted
again with the same effective tick; a request for another tick meanwhile is refused."""
import sys
import unittest

import rospy
import rostest
from glocal_msgs.msg import Plan
from glocal_msgs.srv import RequestReplan


class PlannerRequests(unittest.TestCase):
    def test_retry_accepted_and_other_tick_refused(self):
        rospy.init_node("planner_request_tester")
        plans = []
        rospy.Subscriber("plan", Plan, plans.append, queue_size=10)
        rospy.wait_for_service("request_replan", 30)
        request = rospy.ServiceProxy("request_replan", RequestReplan)
        first = request("agent_0", 5)
        self.assertTrue(first.accepted, first.message)
        retry = request("environment", 5)
        self.assertTrue(retry.accepted, "a retry of the pending request was refused: %s" % retry.message)
        self.assertEqual(retry.effective_tick, first.effective_tick)
        other = request("agent_1", 7)
        self.assertFalse(other.accepted, "a second re-plan started while tick 5's is pending")
        self.assertIn("tick 5", other.message)
        # Only plan 0 (the initial plan, latched) is out: no world state came, so nothing was computed.
        self.assertTrue(all(p.plan_id == 0 for p in plans), [p.plan_id for p in plans])


if __name__ == "__main__":
    rostest.rosrun("glocal_system_tests", "planner_request_tester", PlannerRequests, sys.argv)
