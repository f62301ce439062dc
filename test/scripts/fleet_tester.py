#!/usr/bin/python3
"""Judges the fleet stand-in (fleet_sim.test): glocal_fleet/fleet_sim_node on the warehouse mission,
driven through actionlib as a navigation client would, checked against this script's own reading
of the mission and its map (a breadth-first search for goals a few cells from each robot):

- a goal is reached (SUCCEEDED) no sooner than its straight-line distance at the robot's speed, and
  the robot's odometry and its tf frame map -> <robot>/base_footprint then stand on the goal;
- a second goal preempts the first (the first PREEMPTED, the second SUCCEEDED);
- a cancelled goal is PREEMPTED and the robot stays where it stopped;
- a goal on an obstacle is REJECTED;
- the injected faults: agent_4:abort@0 aborts its goal, agent_5:stop@0 leaves its goal active and the
  robot still, agent_6:freeze@1 silences its tf and odometry while the others go on.
"""
import math
import os
import sys
import threading
import time
import unittest
from collections import deque

import yaml

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from map_checker import Grid  # noqa: E402


def cell_of(grid, x, y):
    return int(math.floor((x - grid.origin[0]) / grid.cell)), int(math.floor((y - grid.origin[1]) / grid.cell))


def centre(grid, c):
    return grid.origin[0] + (c[0] + 0.5) * grid.cell, grid.origin[1] + (c[1] + 0.5) * grid.cell


def cell_at_depth(grid, start, depth, avoid=()):
    """A free cell `depth` 8-connected moves (no corner cutting) from `start`, by BFS."""
    seen = {start: 0}
    todo = deque([start])
    while todo:
        c = todo.popleft()
        if seen[c] == depth and c not in avoid:
            return c
        for dc in (-1, 0, 1):
            for dr in (-1, 0, 1):
                n = (c[0] + dc, c[1] + dr)
                if n in seen or not grid.is_free(*n):
                    continue
                if dc and dr and not (grid.is_free(c[0] + dc, c[1]) and grid.is_free(c[0], c[1] + dr)):
                    continue
                seen[n] = seen[c] + 1
                todo.append(n)
    raise RuntimeError("no cell %d moves from %s" % (depth, start))


class FleetTester(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        import actionlib
        import rospy
        import tf2_ros
        from move_base_msgs.msg import MoveBaseAction
        from nav_msgs.msg import Odometry
        rospy.init_node("fleet_tester")
        cls.grid = Grid(rospy.get_param("mission_file"))
        cls.mission = cls.grid.mission
        cls.speed = float(cls.mission["mission"].get("v_max", 10.0))
        cls.lock = threading.Lock()
        cls.odom = {}  # robot -> (wall time received, x, y)
        cls.subs = []
        for a in cls.mission["agents"]:
            name = a["name"]
            cls.subs.append(rospy.Subscriber(name + "/odom", Odometry, cls.on_odom, callback_args=name, queue_size=10))
        cls.tf = tf2_ros.Buffer()
        cls.tf_listener = tf2_ros.TransformListener(cls.tf)
        cls.clients = {}
        for a in cls.mission["agents"][:7]:
            for k in (0, 1):
                c = actionlib.SimpleActionClient(a["name"] + "/move_base", MoveBaseAction)
                if not c.wait_for_server(rospy.Duration(30)):
                    raise RuntimeError("no move_base server for " + a["name"])
                cls.clients[(a["name"], k)] = c

    @classmethod
    def on_odom(cls, msg, robot):
        with cls.lock:
            cls.odom[robot] = (time.time(), msg.pose.pose.position.x, msg.pose.pose.position.y)

    def start_cell(self, robot):
        a = next(a for a in self.mission["agents"] if a["name"] == robot)
        return cell_of(self.grid, *a["position"])

    def goal(self, xy):
        from move_base_msgs.msg import MoveBaseGoal
        g = MoveBaseGoal()
        g.target_pose.header.frame_id = "map"
        g.target_pose.pose.position.x, g.target_pose.pose.position.y = xy
        g.target_pose.pose.orientation.w = 1.0
        return g

    def test_1_a_goal_is_reached_on_the_free_path(self):
        import rospy
        from actionlib_msgs.msg import GoalStatus
        start = self.start_cell("agent_0")
        target = centre(self.grid, cell_at_depth(self.grid, start, 4))
        c = self.clients[("agent_0", 0)]
        t0 = time.time()
        c.send_goal(self.goal(target))
        self.assertTrue(c.wait_for_result(rospy.Duration(30)))
        elapsed = time.time() - t0
        self.assertEqual(c.get_state(), GoalStatus.SUCCEEDED)
        s = centre(self.grid, start)
        self.assertGreaterEqual(elapsed, math.hypot(target[0] - s[0], target[1] - s[1]) / self.speed * 0.95)
        time.sleep(0.3)
        with self.lock:
            _, x, y = self.odom["agent_0"]
        self.assertEqual((x, y), target)
        t = self.tf.lookup_transform("map", "agent_0/base_footprint", rospy.Time(0), rospy.Duration(2))
        self.assertEqual((t.transform.translation.x, t.transform.translation.y), target)

    def test_2_a_new_goal_preempts_the_old(self):
        import rospy
        from actionlib_msgs.msg import GoalStatus
        start = self.start_cell("agent_1")
        first = centre(self.grid, cell_at_depth(self.grid, start, 8))
        second = centre(self.grid, cell_at_depth(self.grid, start, 2))
        a, b = self.clients[("agent_1", 0)], self.clients[("agent_1", 1)]
        a.send_goal(self.goal(first))
        time.sleep(0.5)
        b.send_goal(self.goal(second))
        self.assertTrue(b.wait_for_result(rospy.Duration(30)))
        self.assertEqual(b.get_state(), GoalStatus.SUCCEEDED)
        self.assertTrue(a.wait_for_result(rospy.Duration(5)))
        self.assertEqual(a.get_state(), GoalStatus.PREEMPTED)

    def test_3_a_cancelled_goal_stops_the_robot(self):
        import rospy
        from actionlib_msgs.msg import GoalStatus
        start = self.start_cell("agent_2")
        c = self.clients[("agent_2", 0)]
        c.send_goal(self.goal(centre(self.grid, cell_at_depth(self.grid, start, 10))))
        time.sleep(0.8)
        c.cancel_goal()
        self.assertTrue(c.wait_for_result(rospy.Duration(5)))
        self.assertEqual(c.get_state(), GoalStatus.PREEMPTED)
        time.sleep(0.3)
        with self.lock:
            _, x0, y0 = self.odom["agent_2"]
        time.sleep(0.6)
        with self.lock:
            _, x1, y1 = self.odom["agent_2"]
        self.assertEqual((x0, y0), (x1, y1))
        self.assertNotEqual((x0, y0), centre(self.grid, start))  # it had moved before the cancel

    def test_4_a_goal_on_an_obstacle_is_rejected(self):
        import rospy
        from actionlib_msgs.msg import GoalStatus
        wall = next((c, r) for r in range(self.grid.height) for c in range(self.grid.width) if not self.grid.is_free(c, r))
        c = self.clients[("agent_3", 0)]
        c.send_goal(self.goal(centre(self.grid, wall)))
        self.assertTrue(c.wait_for_result(rospy.Duration(10)))
        self.assertEqual(c.get_state(), GoalStatus.REJECTED)

    def test_5_injected_faults(self):
        import rospy
        from actionlib_msgs.msg import GoalStatus
        aborted = self.clients[("agent_4", 0)]
        aborted.send_goal(self.goal(centre(self.grid, cell_at_depth(self.grid, self.start_cell("agent_4"), 3))))
        stopped = self.clients[("agent_5", 0)]
        stopped.send_goal(self.goal(centre(self.grid, cell_at_depth(self.grid, self.start_cell("agent_5"), 3))))
        self.assertTrue(aborted.wait_for_result(rospy.Duration(10)))
        self.assertEqual(aborted.get_state(), GoalStatus.ABORTED)
        self.assertFalse(stopped.wait_for_result(rospy.Duration(3)))  # 3 cells at 2 m/s: 3 s is ample
        self.assertEqual(stopped.get_state(), GoalStatus.ACTIVE)
        with self.lock:
            _, x, y = self.odom["agent_5"]
        self.assertEqual((x, y), centre(self.grid, self.start_cell("agent_5")))
        # agent_6 froze at 1 s: nothing from it for a second while the others go on.
        time.sleep(1.0)
        with self.lock:
            last = dict(self.odom)
        now = time.time()
        self.assertGreater(now - last["agent_6"][0], 1.0)
        self.assertLess(now - last["agent_7"][0], 0.5)


if __name__ == "__main__":
    import rostest
    rostest.rosrun("glocal_system_tests", "fleet_tester", FleetTester, sys.argv)
