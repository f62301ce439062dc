#!/usr/bin/python3
"""Judges a mission run with motion:=navigation behind the fleet stand-in (navigation.test),
from the topics and the result file, by this script's own reading of the mission file:

- the mission ends with every task done, in wall time (`time: wall` in the result file), each
  task completed by an agent that has its capability;
- the robots' tf comes from the fleet stand-in only (no agent publishes a robot's pose);
- every goal an agent sent (`<robot>/move_base/goal`) is the position of one of the mission's
  tasks or depots, in frame map;
- ~expect (a list of "AGENT:CAUSE:KIND:COUNT", COUNT a number or "+" for one or more): the
  result file's failures, counted by agent (or "*" for any), cause and kind; every other agent,
  cause and kind has none;
- a task blocked for a robot (kind blocked) was completed, and not by that robot;
- ~check_replan_cancels: for every planner re-plan (result file replan_intervals), every live
  robot whose goal was under way at the request had it ended (cancelled or preempted) before the
  plan took effect, and no goal went to any robot between request + 2 and the plan's tick - 1
  (the robots idle while the planner works). The goal under way is the last one sent up to
  request + 2 (and before the plan's tick - 1): an agent that has not heard of the lock yet may
  replace its goal by its next one, and a goal its robot reached (or failed) by request + 2 needs
  no cancel. The re-plan must take more than 5 ticks (the test's planner
  takes 10), or a goal the new plan replaced at once could not be told from one cancelled.
  Ticks of topics other than world_state are the
  latest world state's when they arrived here.

An observer (benchmark.launch observers:=[navigation_checker]): READY once its subscriptions are
connected, so it sees the mission from tick 0.
"""
import math
import os
import sys
import threading
import time
import unittest

import rospy
import rostest
import yaml
from actionlib_msgs.msg import GoalID, GoalStatus
from glocal_msgs.msg import MissionResult, TickReport, WorldState
from move_base_msgs.msg import MoveBaseActionGoal, MoveBaseActionResult
from tf2_msgs.msg import TFMessage


class NavigationChecker(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("navigation_checker")
        cls.mission = yaml.safe_load(open(rospy.get_param("mission_file")))
        cls.robots = [a["name"] for a in cls.mission["agents"]]
        cls.caps = {a["name"]: set(a["capabilities"]) for a in cls.mission["agents"]}
        cls.need = {t["name"]: t["capability"] for t in cls.mission["tasks"]}
        cls.places = [tuple(t["position"]) for t in cls.mission["tasks"]] + \
            [tuple(d["position"]) for d in cls.mission.get("depots", [])]
        cls.lock = threading.Lock()
        cls.done = threading.Event()
        cls.world_tick = -1
        cls.goals = []      # (robot, tick, goal id, x, y, frame)
        cls.ends = []       # (robot, tick, goal id, status)
        cls.cancels = []    # (robot, tick, goal id)
        cls.tf_senders = {}  # child frame -> set of publishing nodes
        subs = [rospy.Subscriber("world_state", WorldState, cls.on_world, queue_size=None),
                rospy.Subscriber("/tf", TFMessage, cls.on_tf, queue_size=None)]
        for r in cls.robots:
            subs.append(rospy.Subscriber(r + "/move_base/goal", MoveBaseActionGoal, cls.on_goal, r, queue_size=None))
            subs.append(rospy.Subscriber(r + "/move_base/result", MoveBaseActionResult, cls.on_end, r,
                                         queue_size=None))
            subs.append(rospy.Subscriber(r + "/move_base/cancel", GoalID, cls.on_cancel, r, queue_size=None))
        rospy.Subscriber("mission_result", MissionResult, cls.on_result, queue_size=1)
        deadline = time.time() + 60
        while time.time() < deadline and not all(s.get_num_connections() >= 1 for s in subs[:1]):
            time.sleep(0.05)  # waiting for the run's nodes to come up (test set-up only)
        while time.time() < deadline and not all(s.get_num_connections() >= 1 for s in subs[2::3]):
            time.sleep(0.05)  # every robot's action server (the fleet stand-in) publishes its results
        cls.ready_pub = rospy.Publisher("tick_report", TickReport, queue_size=1, latch=True)
        cls.ready_pub.publish(TickReport(reporter="navigation_checker", tick=0, kind=TickReport.READY))

    @classmethod
    def on_world(cls, msg):
        with cls.lock:
            cls.world_tick = max(cls.world_tick, msg.tick)

    @classmethod
    def on_tf(cls, msg):
        sender = msg._connection_header.get("callerid", "?")
        with cls.lock:
            for t in msg.transforms:
                cls.tf_senders.setdefault(t.child_frame_id, set()).add(sender)

    @classmethod
    def on_goal(cls, msg, robot):
        p = msg.goal.target_pose
        with cls.lock:
            cls.goals.append((robot, cls.world_tick, msg.goal_id.id, p.pose.position.x, p.pose.position.y,
                              p.header.frame_id))

    @classmethod
    def on_end(cls, msg, robot):
        with cls.lock:
            cls.ends.append((robot, cls.world_tick, msg.status.goal_id.id, msg.status.status))

    @classmethod
    def on_cancel(cls, msg, robot):
        with cls.lock:
            cls.cancels.append((robot, cls.world_tick, msg.id))

    @classmethod
    def on_result(cls, msg):
        cls.result = msg
        cls.done.set()

    def test_navigation(self):
        timeout = rospy.get_param("~timeout_s", 200.0)
        self.assertTrue(self.done.wait(timeout), "no mission_result within %.0f s" % timeout)
        time.sleep(0.5)  # late action results
        path = rospy.get_param("~result_file")
        data = yaml.safe_load(open(path))
        with self.lock:
            self.check_mission(data)
            self.check_outputs()
            self.check_failures(data)
            if rospy.get_param("~check_replan_cancels", False):
                self.check_replan_cancels(data)

    def check_mission(self, data):
        r = self.result
        self.assertEqual(r.aborted, "", "the mission ended early")
        self.assertEqual((r.tasks_completed, r.tasks_total), (len(self.need), len(self.need)))
        self.assertEqual(data["time"], "wall")
        for task, c in data["completions"].items():
            self.assertIn(self.need[task], self.caps[c["agent"]], "%s done by %s without capability" % (task, c["agent"]))

    def check_outputs(self):
        for r in self.robots:
            senders = self.tf_senders.get(r + "/base_footprint", set())
            self.assertTrue(senders, "no tf of %s" % r)
            self.assertEqual({s.rsplit("/", 1)[-1] for s in senders}, {"fleet_sim"},
                             "%s's tf from %s: only the robot's navigation publishes it" % (r, senders))
        self.assertTrue(self.goals, "no goal was ever sent")
        for robot, tick, _, x, y, frame in self.goals:
            self.assertEqual(frame, "map")
            self.assertTrue(any(math.hypot(x - px, y - py) < 1e-6 for px, py in self.places),
                            "%s sent to (%.3f, %.3f), no task or depot of the mission" % (robot, x, y))

    def check_failures(self, data):
        failures = data["failures"] or []
        counts = {}
        for f in failures:
            counts.setdefault((f["agent"], f["cause"], f["kind"]), 0)
            counts[(f["agent"], f["cause"], f["kind"])] += 1
        expected = [e.split(":") for e in rospy.get_param("~expect", [])]
        matched = set()
        for agent, cause, kind, count in expected:
            keys = [k for k in counts if (agent in ("*", k[0])) and k[1] == cause and k[2] == kind]
            total = sum(counts[k] for k in keys)
            matched.update(keys)
            if count == "+":
                self.assertGreaterEqual(total, 1, "no %s %s failure of %s: %s" % (cause, kind, agent, failures))
            else:
                self.assertEqual(total, int(count), "%s %s failures of %s: %s" % (cause, kind, agent, failures))
        self.assertEqual(sorted(set(counts) - matched), [], "unexpected failures")
        for f in failures:
            if f["kind"] != "blocked":
                continue
            for task in f["tasks"]:
                doer = data["completions"][task]["agent"]
                self.assertNotEqual(doer, f["agent"], "%s, which %s could not reach, was done by it" % (task, doer))
            self.assertTrue(any(e[0] == f["agent"] and e[3] in (GoalStatus.ABORTED, GoalStatus.REJECTED)
                                for e in self.ends), "%s has a blocked task but no goal of it failed" % f["agent"])

    def check_replan_cancels(self, data):
        intervals = data["replan_intervals"] or []
        self.assertTrue(intervals, "no re-plan")
        broken_at = {f["agent"]: f["tick"] for f in data["failures"] or [] if f["kind"] == "full"}
        for i in intervals:
            req, eff = i["requested_tick"], i["effective_tick"]
            # Only a plan that takes a while tells a cancelled goal from one the plan replaced.
            self.assertGreater(eff - req, 5, "the re-plan of tick %d took effect at %d: too fast to judge" % (req, eff))
            for robot in self.robots:
                if broken_at.get(robot, 1 << 30) <= req:
                    continue
                # The last goal sent up to req + 2: an agent that has not yet heard of the lock
                # may still replace its goal by the next one (which preempts it on the server);
                # that one is then the goal its agent must cancel.
                sent = [g for g in self.goals if g[0] == robot and g[1] <= min(req + 2, eff - 2)]
                if not sent:
                    continue
                last = sent[-1][2]
                # Ended before the request, or reached (or failed) on its own within the 2 ticks
                # its agent may take to hear of the lock: nothing left to cancel.
                ended = [e for e in self.ends if e[2] == last and (e[1] <= req or (
                    e[1] <= req + 2 and e[3] not in (GoalStatus.PREEMPTED, GoalStatus.RECALLED)))]
                if ended:
                    continue
                story = self.story(robot, req, eff)
                stopped = [e for e in self.ends if e[2] == last and e[3] in (GoalStatus.PREEMPTED, GoalStatus.RECALLED)]
                self.assertTrue(stopped, "%s's goal under way at the re-plan of tick %d was never cancelled: %s" %
                                (robot, req, story))
                self.assertLess(stopped[0][1], eff, "%s's goal was cancelled only after the plan of tick %d: %s" %
                                (robot, req, story))
                self.assertTrue(any(c[0] == robot and c[2] in (last, "") for c in self.cancels),
                                "%s's goal ended without a cancel from its agent: %s" % (robot, story))
            idle = [g for g in self.goals if req + 2 < g[1] < eff - 1]
            self.assertEqual(idle, [], "goals sent while the planner worked (ticks %d-%d)" % (req, eff))

    def story(self, robot, req, eff):
        """The robot's goals, ends and cancels from a little before the request to the plan."""
        events = [("goal", g[1], g[2]) for g in self.goals if g[0] == robot] + \
            [("end %d" % e[3], e[1], e[2]) for e in self.ends if e[0] == robot] + \
            [("cancel", c[1], c[2]) for c in self.cancels if c[0] == robot]
        return ", ".join("%s@%d %s" % (what, tick, gid[-12:]) for what, tick, gid in
                         sorted(events, key=lambda e: e[1]) if req - 20 <= tick <= eff)


if __name__ == "__main__":
    rostest.rosrun("glocal_system_tests", "navigation_checker", NavigationChecker, sys.argv)
