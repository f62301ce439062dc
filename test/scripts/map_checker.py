#!/usr/bin/python3
"""Judges a mission on a grid map (map.test) from the topics, by this script's own reading of the
mission file and its MovingAI map:

- `map` (latched nav_msgs/OccupancyGrid, frame `map`): the map file's size, cell size, origin and
  cells (0 free, 100 blocked; the file lists the top row first, the message the bottom row);
- every agent position in every world state lies on a free cell and on the lattice of 8-connected
  moves between free cell centres without corner cutting: on a centre, or part-way along a
  straight move between two free side-by-side cells, or along a diagonal of a free 2 x 2 block;
- every robot's pose on tf (`map` -> `<robot>/base_footprint`) lies on that lattice too, and each
  robot's remaining route (`<robot>/route`, nav_msgs/Path in `map`) runs from a lattice point
  along straight runs of free moves (each leg axis-aligned or diagonal, over free cells, a
  diagonal only through free 2 x 2 blocks) and ends at one of the mission's tasks;
- the mission ends with every task done.

An observer (benchmark.launch observers:=[map_checker]): READY once its subscriptions are
connected, so it sees every world state from tick 0.
"""
import math
import os
import sys
import threading
import time
import unittest

import yaml

EPS = 1e-9


def read_movingai(path):
    """Rows of booleans (True = free), bottom row first."""
    with open(path) as f:
        lines = f.read().splitlines()
    height = int(lines[1].split()[1])
    width = int(lines[2].split()[1])
    rows = [[c in ".GS" for c in line[:width]] for line in lines[4:4 + height]]
    return list(reversed(rows)), width, height


class Grid:
    def __init__(self, mission_path):
        with open(mission_path) as f:
            self.mission = yaml.safe_load(f)
        entry = self.mission["map"]
        path = os.path.join(os.path.dirname(mission_path), entry["file"])
        self.free, self.width, self.height = read_movingai(path)
        self.cell = float(entry["cell_size"])
        self.origin = [float(v) for v in entry.get("origin", [0, 0])]
        if float(entry.get("robot_radius", 0)) != 0:
            raise ValueError("map_checker judges maps without inflation (robot_radius 0)")

    def is_free(self, col, row):
        return 0 <= col < self.width and 0 <= row < self.height and self.free[row][col]

    def block_free(self, col, row):
        return all(self.is_free(col + dc, row + dr) for dc in (0, 1) for dr in (0, 1))

    def on_lattice(self, x, y):
        """Why (x, y) is not a place a robot driving the 8-connected moves can be, or None."""
        u = (x - self.origin[0]) / self.cell - 0.5
        v = (y - self.origin[1]) / self.cell - 0.5
        cu, cv = math.floor(u + EPS), math.floor(v + EPS)
        fu, fv = u - cu, v - cv  # in [−EPS, 1)
        on_col, on_row = abs(fu) <= 1e-7, abs(fv) <= 1e-7
        if on_col and on_row:
            return None if self.is_free(cu, cv) else "on the centre of a blocked cell (%d, %d)" % (cu, cv)
        if on_col:
            ok = self.is_free(cu, cv) and self.is_free(cu, cv + 1)
            return None if ok else "between cells (%d, %d) and (%d, %d), not both free" % (cu, cv, cu, cv + 1)
        if on_row:
            ok = self.is_free(cu, cv) and self.is_free(cu + 1, cv)
            return None if ok else "between cells (%d, %d) and (%d, %d), not both free" % (cu, cv, cu + 1, cv)
        if abs(fu - fv) <= 1e-7 or abs(fu + fv - 1.0) <= 1e-7:
            return None if self.block_free(cu, cv) else "on a diagonal of the block at (%d, %d), which is not free" % (cu, cv)
        return "off the lattice of moves (%.6f, %.6f cells)" % (u, v)

    def on_moves(self, a, b):
        """Why the straight leg a -> b is not a run of free moves, or None."""
        du, dv = (b[0] - a[0]) / self.cell, (b[1] - a[1]) / self.cell
        if not (abs(du) < 1e-7 or abs(dv) < 1e-7 or abs(abs(du) - abs(dv)) < 1e-7):
            return "leg (%.3f, %.3f) -> (%.3f, %.3f) is neither straight nor diagonal" % (a + b)
        steps = max(1, int(round(max(abs(du), abs(dv)) * 20)))
        for k in range(steps + 1):
            why = self.on_lattice(a[0] + (b[0] - a[0]) * k / steps, a[1] + (b[1] - a[1]) * k / steps)
            if why:
                return "leg (%.3f, %.3f) -> (%.3f, %.3f): %s" % (a + b + (why,))
        return None


class MapChecker(unittest.TestCase):
    def test_map_topic_and_motion(self):
        import rospy
        from glocal_msgs.msg import MissionResult, TickReport, WorldState
        from nav_msgs.msg import OccupancyGrid, Path
        from tf2_msgs.msg import TFMessage
        rospy.init_node("map_checker")
        grid = Grid(rospy.get_param("mission_file"))
        lock = threading.Lock()
        bad, seen = [], [0]

        def on_world(msg):
            with lock:
                for a in msg.agents:
                    seen[0] += 1
                    why = grid.on_lattice(a.x, a.y)
                    if why and len(bad) < 10:
                        bad.append("tick %d, %s at (%.9f, %.9f): %s" % (msg.tick, a.agent, a.x, a.y, why))
        world_sub = rospy.Subscriber("world_state", WorldState, on_world, queue_size=None)
        names = [a["name"] for a in grid.mission["agents"]]
        task_at = {(t["position"][0], t["position"][1]) for t in grid.mission["tasks"]}
        posed, routes = set(), [0]

        def on_tf(msg):
            with lock:
                for t in msg.transforms:
                    robot = t.child_frame_id.split("/")[0]
                    if t.child_frame_id != robot + "/base_footprint" or robot not in names:
                        continue
                    posed.add(robot)
                    why = "parent frame %s" % t.header.frame_id if t.header.frame_id != "map" else \
                        grid.on_lattice(t.transform.translation.x, t.transform.translation.y)
                    if why and len(bad) < 10:
                        bad.append("tf of %s: %s" % (robot, why))

        def on_route(msg, robot):
            with lock:
                routes[0] += 1
                points = [(p.pose.position.x, p.pose.position.y) for p in msg.poses]
                why = None if msg.header.frame_id == "map" and points else "frame %r, %d poses" % (msg.header.frame_id, len(points))
                why = why or grid.on_lattice(*points[0])
                for a, b in zip(points, points[1:]):
                    why = why or grid.on_moves(a, b)
                if not why and len(points) > 1 and points[-1] not in task_at:
                    why = "ends at (%.3f, %.3f), not a task" % points[-1]
                if why and len(bad) < 10:
                    bad.append("route of %s: %s" % (robot, why))
        tf_sub = rospy.Subscriber("/tf", TFMessage, on_tf, queue_size=None)
        route_subs = [rospy.Subscriber(robot + "/route", Path, on_route, callback_args=robot, queue_size=None)
                      for robot in names]
        deadline = time.time() + 60

        def linked():  # the environment's world states, every agent's tf and route
            return world_sub.get_num_connections() >= 1 and tf_sub.get_num_connections() >= len(names) and \
                all(r.get_num_connections() >= 1 for r in route_subs)
        while not linked() and time.time() < deadline:
            time.sleep(0.05)  # waiting for the run's nodes to come up (test set-up only)
        self.assertTrue(linked(), "the run's publishers never all connected")

        ready = rospy.Publisher("tick_report", TickReport, queue_size=1, latch=True)
        ready.publish(TickReport(reporter="map_checker", tick=0, kind=TickReport.READY))

        grid_msg = rospy.wait_for_message("map", OccupancyGrid, timeout=60)
        self.assertEqual(grid_msg.header.frame_id, "map")
        self.assertEqual((grid_msg.info.width, grid_msg.info.height), (grid.width, grid.height))
        self.assertAlmostEqual(grid_msg.info.resolution, grid.cell, places=6)
        self.assertEqual((grid_msg.info.origin.position.x, grid_msg.info.origin.position.y), tuple(grid.origin))
        expected = [0 if grid.free[r][c] else 100 for r in range(grid.height) for c in range(grid.width)]
        self.assertEqual(list(grid_msg.data), expected, "the OccupancyGrid's cells differ from the map file")

        results = []
        rospy.Subscriber("mission_result", MissionResult, results.append, queue_size=1)
        deadline = time.time() + rospy.get_param("~timeout_s", 150.0)
        while not results and time.time() < deadline:
            with lock:
                if bad:
                    break  # a robot off its moves: no need to wait for the end
            time.sleep(0.1)  # waiting for the mission to end (test only)
        with lock:
            self.assertEqual(bad, [], "\n".join(bad))
        self.assertTrue(results, "no mission_result")
        result = results[0]
        self.assertEqual(result.aborted, "", "the mission was aborted")
        with lock:
            # A subscriber that lags behind loses world states from the publisher's queue (4):
            # every position seen is checked, and there must be many.
            self.assertGreater(seen[0], 20 * len(grid.mission["agents"]), "too few positions seen")
            self.assertEqual(posed, set(names), "robots without a tf pose")
            self.assertGreater(routes[0], 10 * len(names), "too few routes seen")
        self.assertEqual(result.tasks_completed, len(grid.mission["tasks"]))


if __name__ == "__main__":
    import rostest
    rostest.rosrun("glocal_system_tests", "map_checker", MapChecker, sys.argv)
