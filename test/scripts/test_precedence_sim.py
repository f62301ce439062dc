#!/usr/bin/python3
"""The ECTSP extensions under every approach and failure kind, in process: glocal_sim runs
config/missions/precedence_1.yaml (precedence chains, two depots, own speeds) for the four
approaches x full, partial and mixed failures x several seeds, and precedence_checker.check judges
each result file (pairs kept, units repaired whole, every survivor at a depot, the makespan
counting the last arrival). At least one failure of the grid must hit two linked pending tasks
under each approach, so the unit rules are exercised.

usage: test_precedence_sim.py GLOCAL_SIM MISSION.yaml
"""
import os
import subprocess
import sys
import tempfile
import unittest

import yaml

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from precedence_checker import check  # noqa: E402

SIM = sys.argv[1] if len(sys.argv) > 1 else "devel/lib/glocal_sim/glocal_sim"
MISSION = sys.argv[2] if len(sys.argv) > 2 else "config/missions/precedence_1.yaml"


class PrecedenceSim(unittest.TestCase):
    def test_every_approach_and_failure_kind(self):
        with open(MISSION) as f:
            mission = yaml.safe_load(f)
        linked = {t["name"] for t in mission["tasks"] if t.get("before")} | \
                 {s for t in mission["tasks"] for s in t.get("before", [])}
        with tempfile.TemporaryDirectory() as d:
            for approach in ("glocal", "planner", "agents", "adaptive"):
                hit = False
                for kind in ("full", "partial", "mixed"):
                    for seed in (3, 5, 22):
                        with self.subTest(approach=approach, kind=kind, seed=seed):
                            out = os.path.join(d, "r.yaml")
                            r = subprocess.run([SIM, MISSION, "--approach", approach, "--failures", "2", "--seed", str(seed),
                                                "--failure-kind", kind, "-o", out], capture_output=True, text=True, timeout=120)
                            self.assertEqual(r.returncode, 0, r.stderr)
                            with open(out) as f:
                                result = yaml.safe_load(f)
                            broken = check(mission, result, None, approach)
                            self.assertEqual(broken, [], "\n".join(broken))
                            hit = hit or any(len(set(x["tasks"]) & linked) >= 2 for x in result["failures"])
                self.assertTrue(hit, "%s: no failure hit two linked tasks" % approach)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
