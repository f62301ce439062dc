#!/usr/bin/python3
"""rostest: the viz node's markers agree with the world state they show (docs/running.md, "Watching a mission".

Every MarkerArray names its tick in the status line ("... tick N ..."); the checker keeps every
world state by tick and compares each frame with the world state of its tick: one agent marker
per mission agent where the world state puts it, one task marker per mission task, a failed
mark and a FAILED label exactly for the broken agents, done tasks dimmed, a route per live agent
with tasks left, and the planner line saying "planning" exactly while a re-plan is pending.
It needs a frame shown after the first failure and the frame of the mission's end.
"""
import re
import sys
import threading
import time
import unittest

import rospy
import rostest
import yaml
from glocal_msgs.msg import MissionResult, TickReport, WorldState
from visualization_msgs.msg import Marker, MarkerArray

TICK = re.compile(r"tick (\d+)")
DONE_ALPHA = 0.15


class MarkerChecker(unittest.TestCase):
    def test_markers_match_world_state(self):
        rospy.init_node("marker_checker")
        with open(rospy.get_param("mission_file")) as f:
            mission = yaml.safe_load(f)
        agents = [a["name"] for a in mission["agents"]]
        tasks = [t["name"] for t in mission["tasks"]]
        worlds, frames = {}, []
        cv = threading.Condition()
        result = []

        def on_world(msg):
            with cv:
                worlds[msg.tick] = msg
                cv.notify_all()

        def on_markers(msg):
            with cv:
                frames.append(msg)
                cv.notify_all()

        def on_result(msg):
            with cv:
                result.append(msg)
                cv.notify_all()

        subs = [rospy.Subscriber("world_state", WorldState, on_world, queue_size=1000),
                rospy.Subscriber("markers", MarkerArray, on_markers, queue_size=1000),
                rospy.Subscriber("mission_result", MissionResult, on_result, queue_size=1)]
        # An observer of the clock (benchmark.launch observers:=[marker_checker]): READY once linked.
        deadline = time.time() + 60
        while any(s.get_num_connections() < 1 for s in subs) and time.time() < deadline:
            time.sleep(0.05)  # waiting for the run's nodes to come up (test set-up only)
        self.assertTrue(all(s.get_num_connections() >= 1 for s in subs), "the run's publishers never connected")
        ready = rospy.Publisher("tick_report", TickReport, queue_size=1, latch=True)
        ready.publish(TickReport(reporter="marker_checker", tick=0, kind=TickReport.READY))
        with cv:
            self.assertTrue(cv.wait_for(lambda: result, 150.0), "the mission never ended")
        time.sleep(1.0)  # wall time (sim time stops with the mission): the last frame (at most 1 / viz/publish_rate_hz after the last change)
        with cv:
            checked, after_failure = self.check_frames(frames, worlds, agents, tasks)
        self.assertGreater(after_failure, 0, "no frame showed a failure")
        self.assertGreater(checked, 3, "too few frames matched to a world state")
        # The last frame shows the end: every task done, so every task dimmed.
        last = [m for m in frames[-1].markers if m.ns == "tasks"]
        self.assertEqual(len(last), len(tasks))
        self.assertTrue(all(abs(m.color.a - DONE_ALPHA) < 1e-6 for m in last), "a task is not dimmed at the end")

    def check_frames(self, frames, worlds, agents, tasks):
        checked = after_failure = 0
        for frame in frames:
            self.assertEqual(frame.markers[0].action, Marker.DELETEALL, "a frame must start by clearing the last")
            by_ns = {}
            for m in frame.markers[1:]:
                by_ns.setdefault(m.ns, {})[m.id] = m
                self.assertEqual(m.header.frame_id, "map")
            status = by_ns["status"][0].text
            found = TICK.search(status)
            if not found:
                continue  # drawn before the viz node's first world state
            w = worlds.get(int(found.group(1)))
            tick = int(found.group(1))
            if w is None:
                continue  # before this checker's first world state
            checked += 1
            self.assertEqual(sorted(by_ns["agents"]), list(range(len(agents))), status)
            self.assertEqual(sorted(by_ns["tasks"]), list(range(len(tasks))), status)
            broken = set(w.broken_agents)
            after_failure += bool(broken)
            failed_ids = set(by_ns.get("failed", {}))
            self.assertEqual(failed_ids, {agents.index(a) for a in broken}, "failed marks at tick %d" % tick)
            for a in w.agents:
                i = agents.index(a.agent)
                body = by_ns["agents"][i]
                self.assertAlmostEqual(body.pose.position.x, a.x, places=6)
                self.assertAlmostEqual(body.pose.position.y, a.y, places=6)
                label = by_ns["agent_labels"][i].text
                self.assertEqual("FAILED" in label, a.agent in broken, label)
                has_route = i in by_ns.get("routes", {})
                self.assertEqual(has_route, a.agent not in broken and bool(a.allocated_tasks), "route of %s" % a.agent)
                if has_route:
                    self.assertEqual(len(by_ns["routes"][i].points), 1 + len(a.allocated_tasks))
            dimmed = {tasks[i] for i, m in by_ns["tasks"].items() if abs(m.color.a - DONE_ALPHA) < 1e-6}
            done = set(w.completed_tasks)
            # A task both done and highlighted (a stale negotiation) cannot be: negotiations end with the tick.
            self.assertEqual(dimmed, done, "dimmed tasks at tick %d" % tick)
            planning = "planning" in by_ns["status"][1].text
            self.assertEqual(planning, w.replan_pending, by_ns["status"][1].text)
            self.assertIn("%d/%d tasks done" % (len(done), len(tasks)), status)
        return checked, after_failure


if __name__ == "__main__":
    rostest.rosrun("glocal_system_tests", "marker_checker", MarkerChecker, sys.argv)
