#!/usr/bin/python3
"""The trust boundary (docs/trust.md), tried on real missions: while roslaunch runs a mission, a
seeded rogue node (test/scripts/rogue_node.py) publishes forged and malformed messages on every
topic the nodes subscribe to and calls every service with forged arguments. Judged: no node dies,
no forged call is granted, the nodes log their refusals, the mission completes every task, and
the result file equals glocal_sim's (what the undisturbed run gives) line for line, wall time
aside. Several seeds, both approaches.

usage: test_intruder.py LAUNCH_FILE GLOCAL_SIM MISSIONS_DIR
"""
import os
import re
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "scripts"))
from launch_util import Launch  # noqa: E402

LAUNCH = sys.argv[1] if len(sys.argv) > 1 else "launch/benchmark.launch"
SIM = sys.argv[2] if len(sys.argv) > 2 else "devel/lib/glocal_sim/glocal_sim"
MISSIONS = sys.argv[3] if len(sys.argv) > 3 else "config/missions"
# (problem, failures, approach, run seed, rogue seed): both approaches, local repair and re-plans.
CASES = [(1, 2, "glocal", 13, 1), (1, 2, "planner", 12, 2), (2, 1, "glocal", 22, 3), (3, 3, "planner", 31, 4),
         (3, 3, "glocal", 32, 5)]


def without_wall_time(path):
    with open(path) as f:
        return [line for line in f if not line.startswith("wall_time_s:")]


class Intruder(unittest.TestCase):
    def run_case(self, d, problem, failures, approach, seed, rogue_seed):
        mission = os.path.abspath(os.path.join(MISSIONS, "problem_%d.yaml" % problem))
        ros, sim = os.path.join(d, "ros.yaml"), os.path.join(d, "sim.yaml")
        # 100 ticks/s at most, so the rogue has the whole mission to try; it is a clock observer,
        # so tick 0 waits for it.
        launch = Launch(LAUNCH, ["mission:=" + mission, "approach:=" + approach, "failures:=%d" % failures,
                                 "seed:=%d" % seed, "result:=" + ros, "rate:=100", "observers:=[rogue]"])
        rogue = subprocess.Popen(["/usr/bin/python3", os.path.join(HERE, "rogue_node.py"), "--seed", str(rogue_seed),
                                  "--mission", mission, "--seconds", "200"],
                                 env=launch.env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        try:
            r = launch.wait(240)
        finally:
            try:
                rogue_out = rogue.communicate(timeout=30)[0]
            except subprocess.TimeoutExpired:
                rogue.kill()
                rogue_out = rogue.communicate()[0]
        self.assertIn("0 granted", rogue_out, rogue_out[-2000:])
        self.assertNotIn("process has died", r.stdout, r.stdout[-3000:] + "\nrogue: " + rogue_out[-1000:])
        self.assertIn("refused", r.stdout)  # the nodes said what they refused
        self.assertTrue(os.path.exists(ros), r.stdout[-3000:])
        with open(ros) as f:
            text = f.read()
        self.assertNotIn("\naborted:", text)
        total = re.search(r"tasks: \{total: (\d+), completed: (\d+)", text)
        self.assertEqual(total.group(1), total.group(2), "tasks lost")
        s = subprocess.run([SIM, mission, "--approach", approach, "--failures", str(failures), "--seed", str(seed),
                            "-o", sim], capture_output=True, text=True, timeout=240)
        self.assertEqual(s.returncode, 0, s.stderr)
        self.assertEqual(without_wall_time(sim), without_wall_time(ros), "the rogue changed the result")
        return "%s; result equal to glocal_sim's" % rogue_out.strip().splitlines()[-1]

    def test_forged_inputs_change_nothing(self):
        with tempfile.TemporaryDirectory() as d:
            for case in CASES:
                with self.subTest(case=case):
                    print("intruder %s: %s" % (case, self.run_case(d, *case)), flush=True)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])
