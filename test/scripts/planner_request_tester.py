#!/usr/bin/python3
"""rostest: the planner's re-plan requests (planner_requests.test). A retry of the request being
computed (its requester lost sight of the planner, or the environment took over) is accepted
again with the same effective tick; a request for another tick meanwhile is refused."""
import sys
import time
import unittest

import rospy
import rostest
from glocal_msgs.msg import Plan, WorldState
from glocal_msgs.srv import RequestReplan


class PlannerRequests(unittest.TestCase):
    def test_retry_accepted_and_other_tick_refused(self):
        rospy.init_node("planner_request_tester")
        plans = []
        rospy.Subscriber("plan", Plan, plans.append, queue_size=10)
        rospy.wait_for_service("request_replan", 30)
        def request_as(name):  # rospy lets a client set its caller id: the test stands in for each node
            node = name + "_node" if name.startswith("agent_") else name  # an agent's node is <agent>_node
            return rospy.ServiceProxy("request_replan", RequestReplan, headers={"callerid": rospy.resolve_name(node)})
        # Refused: a name not in the mission, an agent's name from another node.
        for proxy, requester in [(request_as("intruder"), "intruder"), (request_as("agent_2"), "intruder"),
                                 (rospy.ServiceProxy("request_replan", RequestReplan), "agent_2")]:
            refused = proxy(requester, 4294967295)
            self.assertFalse(refused.accepted, requester)
            self.assertIn("refused", refused.message)
        # Nothing before the first world state; then the environment's stand-in sends world state 4.
        early = request_as("agent_0")("agent_0", 5)
        self.assertFalse(early.accepted, "a re-plan was accepted before any world state")
        world = rospy.Publisher("/stand_in/environment/world_state", WorldState, queue_size=1, latch=True)
        world.publish(WorldState(tick=4))
        deadline = time.time() + 20
        first = early
        while not first.accepted and time.time() < deadline:
            time.sleep(0.1)  # until the planner has the world state (test set-up only)
            first = request_as("agent_0")("agent_0", 5)
        self.assertTrue(first.accepted, first.message)
        retry = request_as("environment")("environment", 5)
        self.assertTrue(retry.accepted, "a retry of the pending request was refused: %s" % retry.message)
        self.assertEqual(retry.effective_tick, first.effective_tick)
        other = request_as("agent_1")("agent_1", 3)  # a tick the world state has passed: not ahead
        self.assertFalse(other.accepted, "a second re-plan started while tick 5's is pending")
        self.assertIn("tick 5", other.message)
        ahead = request_as("agent_1")("agent_1", 7)  # world state 4 is the latest: tick 7 is ahead
        self.assertFalse(ahead.accepted)
        self.assertIn("ahead of the mission", ahead.message)
        # Only plan 0 (the initial plan, latched) is out: world state 6 never came, so nothing was computed.
        self.assertTrue(all(p.plan_id == 0 for p in plans), [p.plan_id for p in plans])


if __name__ == "__main__":
    rostest.rosrun("glocal_system_tests", "planner_request_tester", PlannerRequests, sys.argv)
