#!/usr/bin/python3
"""scripts/size_study.py on a synthetic study whose break-evens, trend and paired differences are
worked out by hand, and its refusal of a GLocal run that called the planner; scripts/calibrate.py's
reports on runs whose shares and goal counts are worked out by hand."""
import csv
import os
import subprocess
import sys
import tempfile
import unittest

SCRIPTS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts")
sys.path.insert(0, SCRIPTS)
import calibrate  # noqa: E402

COLUMNS = ["instance", "failures", "approach", "run", "seed", "status", "makespan_ticks", "replans_planner",
           "replans_agents", "executions", "wall_time_s", "replan_ticks", "failure_kind"]
# Size 10 (missions 1, 2): GLocal 100; planner-only 96 / 98 / 104 at costs 2 / 5 / 10, so
# planner - GLocal = -4, -2, +4: break-even 5 + 5 x 2 / 6 = 6.7. Size 20 (missions 3, 4): GLocal
# 200, planner-only 190 / 195 / 200: -10, -5, 0: break-even 5 + 5 x 5 / 5 = 10.0.
PLANNER = {10: {2: 96, 5: 98, 10: 104}, 20: {2: 190, 5: 195, 10: 200}}
GLOCAL = {10: 100, 20: 200}
MISSIONS = {1: 10, 2: 10, 3: 20, 4: 20}


def row(instance, approach, run, makespan, cost, planner_calls=0):
    return dict(instance=instance, failures=1, approach=approach, run=run, seed=run, status="ok",
                makespan_ticks=makespan, replans_planner=planner_calls, replans_agents=1 - min(planner_calls, 1),
                executions=MISSIONS[instance], wall_time_s=0.1, replan_ticks=cost, failure_kind="full")


def write(folder, rows):
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, "runs.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS)
        w.writeheader()
        w.writerows(rows)


class SizeStudy(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.study = self.dir.name
        rows = []
        for i, size in MISSIONS.items():
            for run in (1, 2, 3):
                rows.append(row(i, "glocal", run, GLOCAL[size], 5))
                rows += [row(i, "planner", run, m, c, 1) for c, m in PLANNER[size].items()]
        write(os.path.join(self.study, "deterministic"), rows)
        self.rows = rows
        # The append ablation: 10 ticks slower everywhere; planner - it = -14, -12, -6: never >= 0.
        write(os.path.join(self.study, "append"),
              [dict(r, makespan_ticks=r["makespan_ticks"] + 10) for r in rows if r["approach"] == "glocal"])

    def tearDown(self):
        self.dir.cleanup()

    def run_script(self):
        return subprocess.run(["/usr/bin/python3", os.path.join(SCRIPTS, "size_study.py"), self.study],
                              capture_output=True, text=True)

    def test_break_even_trend_paired_and_ablation(self):
        r = self.run_script()
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(os.path.join(self.study, "report.md")) as f:
            report = f.read()
        # Every value the same within a size: the bootstrap interval is the point itself.
        self.assertIn("| 10 | 2 | full | 6 | 6.7 | [6.7, 6.7] | 6.7 / 6.7 / 6.7 |", report)
        self.assertIn("| 20 | 2 | full | 6 | 10.0 | [10.0, 10.0] | 10.0 / 10.0 / 10.0 |", report)
        # Missions' own break-evens 6.7, 6.7, 10, 10 against sizes 10, 10, 20, 20: perfectly monotone.
        self.assertIn("Spearman's ρ = +1.00 over 4 missions", report)
        # Cost 5: planner - GLocal = -2 (size 10) and -5 (size 20) in all 6 pairs; every planner
        # makespan smaller: Cliff's delta -1. Two missions, both negative: the exact signed-rank
        # p = 2 x 1/4 = 0.5; Holm over the two settings: min(1, 2 x 0.5) = 1.
        self.assertIn("| 10 | 1 | 2 | 6 | 0.5 | 1 | -1.00 | -2 | [-2, -2] |", report)
        self.assertIn("| 20 | 1 | 2 | 6 | 0.5 | 1 | -1.00 | -5 | [-5, -5] |", report)
        self.assertIn("GLocal ahead in 0 of 2 settings, planner-only in 0.", report)
        self.assertIn("| 10 | 2 | full | 6 | > 10 |", report)  # the ablation never breaks even
        self.assertIn("| append | 10 | full | 2 | 6 | 0.5 | +1.00 | +10 | [+10, +10] |", report)
        self.assertTrue(os.path.getsize(os.path.join(self.study, "fig_break_even_by_size.png")) > 0)

    def test_a_glocal_run_that_called_the_planner_stops_the_study(self):
        rows = [dict(r) for r in self.rows]
        rows[0]["replans_planner"] = 1
        write(os.path.join(self.study, "deterministic"), rows)
        r = self.run_script()
        self.assertEqual(r.returncode, 1)
        self.assertIn("GLocal run (instance 1, failures 1, run 1, full) called the planner 1 times", r.stderr)


class TwoStageBootstrap(unittest.TestCase):
    def test_the_interval_spans_the_missions_not_only_the_runs(self):
        # Costs 2 and 10, GLocal 100. Mission A: planner 99, 103 (d = -1, +3: break-even 4.0);
        # mission B: planner 93, 101 (-7, +1: 9.0); 3 identical runs each. Pooled: medians 96 and
        # 102 (-4, +2: 7.3). Resampling only runs would always give 7.3; resampling the missions
        # draws A twice (4.0) or B twice (9.0) a quarter of the time each: the interval is [4, 9].
        import random
        import size_study
        g = {("A", "full"): {(1, r): 100 for r in (1, 2, 3)}, ("B", "full"): {(1, r): 100 for r in (1, 2, 3)}}
        p = {}
        for m, (low, high) in (("A", (99, 103)), ("B", (93, 101))):
            p[(m, "full", 2)] = {(1, r): low for r in (1, 2, 3)}
            p[(m, "full", 10)] = {(1, r): high for r in (1, 2, 3)}
        missions = [("A", [(1, 1), (1, 2), (1, 3)]), ("B", [(1, 1), (1, 2), (1, 3)])]
        self.assertEqual(size_study.pooled_break_even(p, g, missions, "full", [2, 10]), "7.3")
        self.assertEqual(size_study.bootstrap_break_even(p, g, missions, "full", [2, 10], random.Random(1)), (4.0, 9.0))


class Calibrations(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()

    def tearDown(self):
        self.dir.cleanup()

    def test_first_replies_objective(self):
        # Problem 1: 3 of 4 repairs local (75 %, inside 67-88: 0); problem 2: 1 of 2 (50 %: 0.17 off);
        # objective 0.17.
        rows = [dict(row(1, "glocal", 1, 100, 60), instance=1, replans_agents=3, replans_planner=1),
                dict(row(1, "glocal", 1, 100, 60), instance=2, replans_agents=1, replans_planner=1)]
        write(os.path.join(self.dir.name, "seeded_check_s_0.005"), rows)
        lines = calibrate.first_replies_report(self.dir.name)
        self.assertIn("| 0.005 | 75 · 50 | 1 of 2 | 0.170 |", lines)

    def test_adaptive_goal_count_and_shortfall(self):
        # One cell: planner 100, GLocal 110 -> best 100; adaptive 104: missed by 4.
        base = [row(1, "planner", 1, 100, 5), row(1, "glocal", 1, 110, 5)]
        write(os.path.join(self.dir.name, "baselines"), base)
        write(os.path.join(self.dir.name, "strategy_planner_factor_1.25"), [row(1, "adaptive", 1, 104, 5)])
        write(os.path.join(self.dir.name, "strategy_planner_factor_1.5"), [row(1, "adaptive", 1, 100, 5)])
        lines = calibrate.adaptive_factor_report(self.dir.name)
        self.assertIn("| 1.25 | 0 of 1 | 4.0 | 4.0 |", lines)
        self.assertIn("| 1.5 | 1 of 1 | 0.0 | 0.0 |", lines)


if __name__ == "__main__":
    unittest.main()
