#!/usr/bin/python3
"""rostest checker of one whole mission run.

Waits for the environment's mission_result and checks, against the mission file:
every task completed; every first completion by an agent with the task's capability and not
after that agent broke; every completion seen on agent_state likewise; the expected number of
failures and of planner / local repairs.

Private params: expect_failures (int), planner_replans (int, -1 = any), agent_replans (int,
-1 = any), min_planner_replans (int), single_execution (bool: every task executed exactly once),
timeout_s (float).
"""
import sys
import threading
import unittest

import rospy
import rostest
import yaml
from glocal_msgs.msg import AgentState, FailureNotice, MissionResult


class MissionChecker(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("mission_checker")
        cls.mission = yaml.safe_load(open(rospy.get_param("mission_file")))
        cls.caps = {a["name"]: set(a["capabilities"]) for a in cls.mission["agents"]}
        cls.need = {t["name"]: t["capability"] for t in cls.mission["tasks"]}
        cls.done = threading.Event()
        cls.result = None
        cls.broken_at = {}
        cls.seen_completions = []  # (agent, task, tick)
        cls.after_break = []
        rospy.Subscriber("failure", FailureNotice, cls.on_failure, queue_size=16)
        rospy.Subscriber("agent_state", AgentState, cls.on_state, queue_size=1000)
        rospy.Subscriber("mission_result", MissionResult, cls.on_result, queue_size=1)

    @classmethod
    def on_failure(cls, msg):
        cls.broken_at.setdefault(msg.agent, msg.tick)

    @classmethod
    def on_state(cls, msg):
        for task in msg.completed_now:
            cls.seen_completions.append((msg.agent, task, msg.tick))
        if msg.agent in cls.broken_at and msg.tick > cls.broken_at[msg.agent]:
            cls.after_break.append((msg.agent, msg.tick))

    @classmethod
    def on_result(cls, msg):
        cls.result = msg
        cls.done.set()

    def test_mission(self):
        timeout = rospy.get_param("~timeout_s", 120.0)
        self.assertTrue(self.done.wait(timeout), "no mission_result within %.0f s" % timeout)
        r = self.result
        total = len(self.mission["tasks"])
        self.assertEqual(r.tasks_total, total)
        self.assertEqual(r.tasks_completed, total, "not every task completed")
        self.assertEqual(sorted(c.task for c in r.completions), sorted(self.need))
        self.assertGreaterEqual(r.executions, total)
        if rospy.get_param("~single_execution", False):
            self.assertEqual(r.executions, total, "some task was executed more than once")

        failures = {f.agent: f for f in r.failures}
        self.assertEqual(len(r.failures), rospy.get_param("~expect_failures"))
        for f in r.failures:
            self.assertIn(f.repaired_by, ("agents", "planner"))
            self.assertEqual(self.broken_at.get(f.agent, f.tick), f.tick)
        for c in r.completions:
            self.assertIn(self.need[c.task], self.caps[c.agent], "%s done by %s without capability" % (c.task, c.agent))
            if c.agent in failures:
                self.assertLessEqual(c.tick, failures[c.agent].tick, "%s completed %s after it broke" % (c.agent, c.task))
        for agent, task, tick in self.seen_completions:
            self.assertIn(self.need[task], self.caps[agent])
            if agent in failures:
                self.assertLessEqual(tick, failures[agent].tick)
        self.assertEqual(self.after_break, [], "a broken agent kept publishing states")

        self.assertEqual(r.replans_planner + r.replans_agents, len(r.failures))
        planner = rospy.get_param("~planner_replans", -1)
        agents = rospy.get_param("~agent_replans", -1)
        if planner >= 0:
            self.assertEqual(r.replans_planner, planner)
        if agents >= 0:
            self.assertEqual(r.replans_agents, agents)
        self.assertGreaterEqual(r.replans_planner, rospy.get_param("~min_planner_replans", 0))
        self.assertGreater(r.makespan_ticks, 0)


if __name__ == "__main__":
    rostest.rosrun("glocal_system_tests", "mission_checker", MissionChecker, sys.argv)
