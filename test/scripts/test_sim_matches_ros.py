#!/usr/bin/python3
"""glocal_sim reproduces the ROS system: for a sample of settings (all three benchmark problems,
0-3 failures, all four approaches, full, partial and mixed failures, the seeded first-replies
model, the lookahead strategy, a mission with precedence, depots and own speeds, a mission on a grid map, agents as
nodelets in one process, world updates that are all keyframes, a different seed each) the result file of glocal_sim is identical, line for line except
wall_time_s, to the one the environment node writes at the end of the roslaunch run with the same
mission, parameters and seed.

usage: test_sim_matches_ros.py LAUNCH_FILE GLOCAL_SIM MISSIONS_DIR
"""
import os
import subprocess
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
from launch_util import roslaunch  # noqa: E402

LAUNCH = sys.argv[1] if len(sys.argv) > 1 else "launch/benchmark.launch"
SIM = sys.argv[2] if len(sys.argv) > 2 else "devel/lib/glocal_sim/glocal_sim"
MISSIONS = sys.argv[3] if len(sys.argv) > 3 else "config/missions"

# (problem, failures, approach, seed): every problem, every failure count, both approaches.
SAMPLE = [(1, 0, "glocal", 11), (1, 1, "planner", 12), (1, 2, "glocal", 13), (1, 3, "planner", 14),
          (2, 0, "planner", 21), (2, 1, "glocal", 22), (2, 2, "planner", 23), (2, 3, "glocal", 24),
          (3, 0, "glocal", 31), (3, 1, "planner", 32), (3, 2, "glocal", 33), (3, 3, "planner", 34),
          (3, 3, "glocal", 34)]
# The research settings (docs/design.md §11): (problem, failures, approach, seed, failure_kind,
# overlay text or "").
RESEARCH = [(1, 2, "agents", 15, "full", ""), (2, 2, "agents", 25, "partial", ""),
            (1, 3, "adaptive", 16, "mixed", ""), (2, 2, "glocal", 26, "partial", ""),
            (3, 2, "planner", 35, "partial", ""),
            (3, 3, "adaptive", 36, "full", "agent: {replan_strategy: makespan, strategy_max_degradation: 0.05}\n"),
            (1, 3, "glocal", 17, "full", "agent: {reply_policy: first_seeded}\n"),
            # The agent nodes run the planner's GA from planner/ to predict it (one failure
            # repaired locally, one by the planner).
            (2, 2, "adaptive", 27, "full", "agent: {replan_strategy: lookahead, strategy_lookahead_share: 0.2}\n"),
            # Told environment/failures: the latency rule before the last failure, the lookahead at it.
            (1, 3, "adaptive", 19, "full", "agent: {replan_strategy: lookahead_last, strategy_lookahead_share: 0.2}\n")]
# The ECTSP extensions (docs/design.md §14): precedence_1 (chains, depots, own speeds), each
# setting with a failure that hits a chain.
PRECEDENCE = [("precedence_1", 2, "glocal", 3, "full"), ("precedence_1", 2, "planner", 3, "full"),
              ("precedence_1", 2, "agents", 22, "full"), ("precedence_1", 3, "adaptive", 3, "partial")]
# A mission on a grid map (config/missions/warehouse.yaml): travel along the map's free paths.
MAP = [("warehouse", 2, "glocal", 3, "full"), ("warehouse", 2, "planner", 3, "full"),
       ("warehouse", 2, "agents", 7, "partial")]
# The agents in one process (nodelets:=true), and world updates that are each a keyframe: the
# transport changes, the result does not.
TRANSPORT = [(2, 3, "glocal", 41, "", ["nodelets:=true"]), (3, 2, "planner", 42, "", ["nodelets:=true"]),
             (1, 3, "adaptive", 43, "", ["nodelets:=true"]),
             (2, 2, "glocal", 44, "environment: {world_keyframe_period_ticks: 1}\n", [])]


def without_wall_time(path):
    with open(path) as f:
        return [line for line in f if not line.startswith("wall_time_s:")]


class SimMatchesRos(unittest.TestCase):
    def compare(self, d, problem, failures, approach, seed, kind="full", overlay="", launch_args=()):
        name = problem if isinstance(problem, str) else "problem_%d" % problem
        mission = os.path.abspath(os.path.join(MISSIONS, name + ".yaml"))
        ros = os.path.join(d, "ros.yaml")
        sim = os.path.join(d, "sim.yaml")
        args = ["mission:=" + mission, "approach:=" + approach, "failures:=%d" % failures, "seed:=%d" % seed,
                "result:=" + ros, "failure_kind:=" + kind] + list(launch_args)
        cmd = [SIM, mission, "--approach", approach, "--failures", str(failures), "--seed", str(seed), "-o", sim,
               "--failure-kind", kind]
        if overlay:
            params = os.path.join(d, "overlay.yaml")
            with open(params, "w") as f:
                f.write(overlay)
            args.append("params:=" + params)
            cmd += ["--params", params]
        r = roslaunch(LAUNCH, args, timeout=240)
        self.assertTrue(os.path.exists(ros), r.stdout[-3000:])
        s = subprocess.run(cmd, capture_output=True, text=True, timeout=240)
        self.assertEqual(s.returncode, 0, s.stderr)
        self.assertEqual(without_wall_time(sim), without_wall_time(ros))
        os.remove(ros)
        os.remove(sim)

    def test_result_files_identical(self):
        with tempfile.TemporaryDirectory() as d:
            for problem, failures, approach, seed in SAMPLE:
                with self.subTest(problem=problem, failures=failures, approach=approach, seed=seed):
                    self.compare(d, problem, failures, approach, seed)

    def test_research_settings_identical(self):
        with tempfile.TemporaryDirectory() as d:
            for problem, failures, approach, seed, kind, overlay in RESEARCH:
                with self.subTest(problem=problem, failures=failures, approach=approach, seed=seed, kind=kind,
                                  overlay=overlay.strip()):
                    self.compare(d, problem, failures, approach, seed, kind, overlay)

    def test_precedence_mission_identical(self):
        with tempfile.TemporaryDirectory() as d:
            for mission, failures, approach, seed, kind in PRECEDENCE:
                with self.subTest(mission=mission, failures=failures, approach=approach, seed=seed, kind=kind):
                    self.compare(d, mission, failures, approach, seed, kind)

    def test_transport_settings_identical(self):
        with tempfile.TemporaryDirectory() as d:
            for problem, failures, approach, seed, overlay, launch_args in TRANSPORT:
                with self.subTest(problem=problem, failures=failures, approach=approach, seed=seed,
                                  overlay=overlay.strip(), launch_args=launch_args):
                    self.compare(d, problem, failures, approach, seed, "full", overlay, launch_args)

    def test_map_mission_identical(self):
        with tempfile.TemporaryDirectory() as d:
            for mission, failures, approach, seed, kind in MAP:
                with self.subTest(mission=mission, failures=failures, approach=approach, seed=seed, kind=kind):
                    self.compare(d, mission, failures, approach, seed, kind)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
