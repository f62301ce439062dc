#!/usr/bin/python3
"""scripts/benchmark.py end to end on a tiny grid (problem 1, 1 failure, 2 runs per approach),
including resuming: finished runs are never run twice."""
import csv
import os
import subprocess
import sys
import tempfile
import unittest

BENCH = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts", "benchmark.py")


def bench(out, runs, *extra):
    return subprocess.run(["/usr/bin/python3", BENCH, "--instances", "1", "--failures", "1", "--runs", str(runs),
                           "--jobs", "2", "--seed", "3", "--out", out, *extra], capture_output=True, text=True,
                          timeout=600)


class Runner(unittest.TestCase):
    def test_tiny_grid_and_resume(self):
        with tempfile.TemporaryDirectory() as out:
            first = bench(out, 1)
            self.assertEqual(first.returncode, 0, first.stderr[-2000:])
            self.assertIn("2 to run", first.stdout)
            second = bench(out, 2)  # as if the 2-run grid had been interrupted after run 1
            self.assertEqual(second.returncode, 0, second.stderr[-2000:])
            self.assertIn("2 already in", second.stdout)
            self.assertIn("2 to run", second.stdout)
            rows = list(csv.DictReader(open(os.path.join(out, "runs.csv"))))
            self.assertEqual(sorted((r["approach"], r["run"]) for r in rows),
                             [("glocal", "1"), ("glocal", "2"), ("planner", "1"), ("planner", "2")])
            for r in rows:
                self.assertEqual(r["status"], "ok", r)
                self.assertEqual(r["instance"], "1")
                self.assertEqual(r["failures"], "1")
                self.assertEqual(int(r["replans_planner"]) + int(r["replans_agents"]), 1)
                self.assertGreater(int(r["makespan_ticks"]), 0)
            self.assertEqual({r["seed"] for r in rows if r["run"] == "1"}, {"311001"})  # shared by approaches
            for name in ("report.md", "fig_makespan.png", "fig_distribution.png", "fig_replans.png"):
                self.assertTrue(os.path.exists(os.path.join(out, name)), name)
            third = bench(out, 2)
            self.assertIn("0 to run", third.stdout)
            self.assertEqual(len(list(csv.DictReader(open(os.path.join(out, "runs.csv"))))), 4)

    def test_a_failed_run_is_recorded_with_its_log(self):
        with tempfile.TemporaryDirectory() as out:
            bad = os.path.join(out, "bad.yaml")
            with open(bad, "w") as f:
                f.write("planner:\n  population: -5\n")
            r = bench(out, 1, "--params", bad, "--approaches", "planner", "--no-analysis")
            self.assertEqual(r.returncode, 0, r.stderr[-2000:])  # the grid goes on; the run is marked
            rows = list(csv.DictReader(open(os.path.join(out, "runs.csv"))))
            self.assertEqual(len(rows), 1)
            self.assertTrue(rows[0]["status"].startswith("failed:exit"), rows[0])
            log = os.path.join(out, "logs", "p1_f1_planner_r01.log")
            self.assertTrue(os.path.exists(log))
            self.assertIn("population", open(log).read())


    def test_sweep_over_replan_cost_and_failure_kind(self):
        with tempfile.TemporaryDirectory() as out:
            # A runs.csv from before the replan_ticks and failure_kind columns: kept, read as the
            # config's re-plan cost and full failures, and rewritten with the new header.
            old = ["instance", "failures", "approach", "run", "seed", "status", "makespan_ticks", "replans_planner",
                   "replans_agents", "executions", "wall_time_s"]
            with open(os.path.join(out, "runs.csv"), "w", newline="") as f:
                w = csv.writer(f)
                w.writerow(old)
                w.writerow([1, 1, "glocal", 1, 311001, "ok", 400, 0, 1, 50, 3.0])
            args = ["--backend", "sim", "--approaches", "agents,adaptive", "--replan-ticks", "5,60",
                    "--failure-kinds", "full,partial", "--no-analysis"]
            r = bench(out, 1, *args)
            self.assertEqual(r.returncode, 0, r.stderr[-2000:])
            self.assertIn("8 runs in the grid, 0 already in", r.stdout)
            rows = list(csv.DictReader(open(os.path.join(out, "runs.csv"))))
            self.assertEqual(len(rows), 9)
            self.assertEqual((rows[0]["approach"], rows[0]["replan_ticks"], rows[0]["failure_kind"]), ("glocal", "", "full"))
            new = rows[1:]
            self.assertEqual(sorted((x["approach"], x["replan_ticks"], x["failure_kind"]) for x in new),
                             sorted((a, c, k) for a in ("agents", "adaptive") for c in ("5", "60")
                                    for k in ("full", "partial")))
            for x in new:
                self.assertEqual(x["status"], "ok", x)
                self.assertEqual(x["seed"], "311001", "every run of a setting meets the same seed")
                if x["approach"] == "agents":
                    self.assertEqual(x["replans_planner"], "0")
            self.assertTrue(os.path.exists(os.path.join(out, "results", "p1_f1_adaptive_r01_rt60_partial.yaml")))
            again = bench(out, 1, *args)
            self.assertIn("8 already in", again.stdout)
            bad = bench(out, 1, "--backend", "sim", "--failure-kinds", "half")
            self.assertEqual(bad.returncode, 2)
            self.assertIn("--failure-kinds: unknown kind 'half'", bad.stderr)
            bad = bench(out, 1, "--backend", "sim", "--replan-ticks", "1")
            self.assertEqual(bad.returncode, 2)
            self.assertIn("must be >= 2", bad.stderr)

if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
