#!/usr/bin/python3
"""With the deterministic re-plan model, the same seed gives the same result file (but wall time)."""
import os
import sys
import tempfile
import unittest

import yaml

# The tools' launcher (scripts/launch_util.py): one implementation for tools and tests.
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
from launch_util import roslaunch  # noqa: E402

LAUNCH = sys.argv[1] if len(sys.argv) > 1 else "launch/benchmark.launch"


class Determinism(unittest.TestCase):
    def run_once(self, approach, path):
        r = roslaunch(LAUNCH, ["mission:=problem_1", "approach:=" + approach, "failures:=2", "seed:=4",
                               "result:=" + path], timeout=180)
        self.assertEqual(r.returncode, 0, (r.stdout + r.stderr)[-2000:])
        with open(path) as f:
            result = yaml.safe_load(f)
        result.pop("wall_time_s")
        return result

    def test_same_seed_same_result(self):
        with tempfile.TemporaryDirectory() as d:
            for approach in ("glocal", "planner"):
                a = self.run_once(approach, os.path.join(d, approach + "_a.yaml"))
                b = self.run_once(approach, os.path.join(d, approach + "_b.yaml"))
                self.assertEqual(a, b, approach)
                self.assertEqual(len(a["failures"]), 2)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
