#!/usr/bin/python3
"""scripts/analyze.py on a small fixed CSV: p-values against a hand computation, repair shares,
and that the report and every figure are written; scripts/regime_analysis.py on a sweep whose
medians, break-even cost and adaptive cell count are worked out by hand."""
import csv
import math
import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
import analyze  # noqa: E402
import regime_analysis  # noqa: E402

COLUMNS = ["instance", "failures", "approach", "run", "seed", "status", "makespan_ticks", "replans_planner",
           "replans_agents", "executions", "wall_time_s"]
PLANNER = [410, 420, 430, 440, 455]
GLOCAL = [400, 405, 415, 425, 435]


def ranksum_by_hand(x, y):
    """Wilcoxon rank-sum statistic with the normal approximation (no ties in the data here)."""
    pooled = sorted(x + y)
    rank = {v: i + 1 for i, v in enumerate(pooled)}
    n1, n2 = len(x), len(y)
    w = sum(rank[v] for v in x)
    mean = n1 * (n1 + n2 + 1) / 2.0
    sd = math.sqrt(n1 * n2 * (n1 + n2 + 1) / 12.0)
    z = (w - mean) / sd
    return 2 * (1 - 0.5 * (1 + math.erf(abs(z) / math.sqrt(2))))


class Analysis(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        rows = []
        for k, (p, g) in enumerate(zip(PLANNER, GLOCAL)):
            rows.append(dict(instance=1, failures=1, approach="planner", run=k + 1, seed=k, status="ok",
                             makespan_ticks=p, replans_planner=1, replans_agents=0, executions=50, wall_time_s=3.0))
            # 4 of 5 GLocal failures repaired locally.
            rows.append(dict(instance=1, failures=1, approach="glocal", run=k + 1, seed=k, status="ok",
                             makespan_ticks=g, replans_planner=int(k == 0), replans_agents=int(k != 0),
                             executions=50, wall_time_s=3.0))
            rows.append(dict(instance=1, failures=0, approach="glocal", run=k + 1, seed=k, status="ok",
                             makespan_ticks=300 + k, replans_planner=0, replans_agents=0, executions=50, wall_time_s=2.0))
        rows.append(dict(instance=1, failures=1, approach="glocal", run=9, seed=9, status="failed:timeout after 300s",
                         makespan_ticks="", replans_planner="", replans_agents="", executions="", wall_time_s=300))
        with open(os.path.join(self.dir.name, "runs.csv"), "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=COLUMNS)
            w.writeheader()
            w.writerows(rows)

    def tearDown(self):
        self.dir.cleanup()

    def test_statistics_and_outputs(self):
        pv, shares = analyze.analyze(self.dir.name)
        self.assertAlmostEqual(pv[(1, 1)], ranksum_by_hand(PLANNER, GLOCAL), places=12)
        self.assertIsNone(pv[(1, 0)])  # no planner runs at 0 failures in this CSV
        self.assertEqual(shares[(1, 1)], (4, 1))
        for name in ("report.md", "fig_makespan.png", "fig_distribution.png", "fig_replans.png"):
            path = os.path.join(self.dir.name, name)
            self.assertTrue(os.path.getsize(path) > 0, name)
        report = open(os.path.join(self.dir.name, "report.md")).read()
        self.assertIn("| 1 | 1 | 4 | 1 | 80 % |", report)
        self.assertIn("%.1e" % ranksum_by_hand(PLANNER, GLOCAL), report)
        self.assertIn("failed:timeout after 300s", report)
        self.assertIn("| 1 | 1 | planner | 5 | 430 |", report)
        # Paired by seed: differences 10, 15, 15, 15, 20 (median +15); Cliff's delta by hand:
        # 410 beats 2 of GLocal's 5 and loses to 3 (-1), 420: +1, 430: +3, 440: +5, 455: +5 -> 13/25.
        self.assertIn("| 1 | 1 | 5 | ", report)
        self.assertIn("| +0.52 | +15 | [", report)



class RegimeAnalysis(unittest.TestCase):
    """Problem 1, full failures, 1 failure, re-plan costs 2 and 10, three runs each:
    planner  cost 2: 100 110 120 (median 110)   cost 10: 130 140 150 (median 140)
    glocal   both:   120 125 130 (median 125)
    adaptive cost 2: 100 110 120 (median 110)   cost 10: 126 126 126 (median 126)
    agents   both:   200 200 200
    planner - glocal: -15 at cost 2, +15 at cost 10 -> break-even 2 + 8 x 15 / 30 = 6.0.
    Adaptive reaches min(planner, glocal) at cost 2 (110 <= 110) but not at 10 (126 > 125): 1 of 2;
    the same against the per-run oracle (below).
    Break-even interval: a resample of the three runs has the median run m of both approaches at
    both costs (every series rises with the run), so planner - glocal is -20 + 5 (m - 1) at cost 2
    and 10 + 5 (m - 1) at 10: break-even 7.33, 6.0, 4.67 for m = 1, 2, 3. m = 1 (two or three of
    the three draws are run 1) has probability 7/27, like m = 3: the 95 % interval is [4.7, 7.3]."""

    def test_break_even_and_adaptive_cells(self):
        data = {("planner", 2): [100, 110, 120], ("planner", 10): [130, 140, 150],
                ("glocal", 2): [120, 125, 130], ("glocal", 10): [120, 125, 130],
                ("adaptive", 2): [100, 110, 120], ("adaptive", 10): [126, 126, 126],
                ("agents", 2): [200] * 3, ("agents", 10): [200] * 3}
        with tempfile.TemporaryDirectory() as d:
            os.makedirs(os.path.join(d, "deterministic"))
            with open(os.path.join(d, "deterministic", "runs.csv"), "w", newline="") as f:
                w = csv.DictWriter(f, fieldnames=COLUMNS + ["replan_ticks", "failure_kind"])
                w.writeheader()
                for (approach, cost), spans in data.items():
                    for run, m in enumerate(spans, 1):
                        w.writerow(dict(instance=1, failures=1, approach=approach, run=run, seed=run, status="ok",
                                        makespan_ticks=m, replans_planner=1, replans_agents=0, executions=50,
                                        wall_time_s=0.1, replan_ticks=cost, failure_kind="full"))
                w.writerow(dict(instance=1, failures=1, approach="glocal", run=9, seed=9, status="failed:x",
                                makespan_ticks="", replans_planner="", replans_agents="", executions="",
                                wall_time_s=0.1, replan_ticks=2, failure_kind="full"))
            # Adaptive under other parameters (lookahead/): 100 105 110 at cost 2 (median 105 <= 110),
            # 124 x 3 at cost 10 (124 <= 125): both cells; one run not ok is counted and left out.
            os.makedirs(os.path.join(d, "lookahead"))
            with open(os.path.join(d, "lookahead", "params.yaml"), "w") as f:
                f.write("# a comment left out\nagent:\n  replan_strategy: lookahead\n")
            with open(os.path.join(d, "lookahead", "runs.csv"), "w", newline="") as f:
                w = csv.DictWriter(f, fieldnames=COLUMNS + ["replan_ticks", "failure_kind"])
                w.writeheader()
                for cost, spans in ((2, [100, 105, 110]), (10, [124, 124, 124])):
                    for run, m in enumerate(spans, 1):
                        w.writerow(dict(instance=1, failures=1, approach="adaptive", run=run, seed=run, status="ok",
                                        makespan_ticks=m, replans_planner=1, replans_agents=0, executions=50,
                                        wall_time_s=0.1, replan_ticks=cost, failure_kind="full"))
                w.writerow(dict(instance=1, failures=1, approach="adaptive", run=4, seed=4, status="failed:x",
                                makespan_ticks="", replans_planner="", replans_agents="", executions="",
                                wall_time_s=0.1, replan_ticks=2, failure_kind="full"))
            sys.argv = ["regime_analysis.py", d]
            regime_analysis.main()
            report = open(os.path.join(d, "report.md")).read()
            self.assertIn("24 runs ok, 1 not ok", report)
            self.assertIn("| 1 | full | 2 | 110 | 125 | 200 | 110 | -15 ", report)
            self.assertIn("| 1 | full | 10 | 140 | 125 | 200 | 126 | +15 ", report)
            self.assertIn("| 1 | 6.0 |", report)
            self.assertIn("| 1 | 50 | 6.0 [4.7, 7.3] |", report)
            self.assertIn("**Adaptive achieves 1 of 2 cells.**", report)
            # The oracle, per run min(planner, glocal): 100 110 120 at cost 2 (median 110, adaptive 110
            # reaches it), 120 125 130 at cost 10 (125; adaptive 126 does not). planner vs glocal by
            # rank sum: a tie at 120 (cost 2) and at 130 (cost 10) leaves |z| = 1.75 < 1.96 in both:
            # no cell where they differ significantly.
            self.assertIn("| 1 | 1 | full | 2 | 110 | 110 | 125 | 110 | yes |", report)
            self.assertIn("reaches the oracle's in 1 of 2 cells. In the 0 cells where", report)
            self.assertIn("7 runs (1 not ok, left out)", report)
            self.assertIn("agent:\n  replan_strategy: lookahead\n```", report)
            self.assertNotIn("a comment left out", report)
            self.assertIn("| 1 | 1 | full | 2 | 105 | 110 | 125 | 110 | yes |", report)
            self.assertIn("| 1 | 1 | full | 10 | 124 | 140 | 125 | 125 | yes |", report)
            self.assertIn("**Lookahead achieves 2 of 2 cells.**", report)
            # Run by run: cost 2 100/105/110 against min(100, 120) 110 (min(110, 125)) 120 -> all 3;
            # cost 10 124 x 3 against 120, 125, 130 -> runs 2 and 3; default adaptive: 3 + 1 (126 <= 130).
            self.assertIn("no worse than the better of the planner-only and GLocal runs in 5 of 6 runs with 1 failure.",
                          report)
            self.assertIn("GLocal runs in 4 of 6 runs with 1 failure.", report)
            self.assertIn("lookahead's median reaches the oracle's in 2 of 2 cells", report)
            for name in ("fig_break_even.png", "fig_break_even_size.png", "fig_adaptive.png"):
                self.assertGreater(os.path.getsize(os.path.join(d, name)), 10000, name)

    def test_break_even_rule(self):
        self.assertEqual(regime_analysis.break_even([2, 10], {2: -15, 10: 15}), "6.0")
        self.assertEqual(regime_analysis.break_even([2, 10], {2: 0, 10: 15}), "<= 2")
        self.assertIsNone(regime_analysis.break_even([2, 10], {2: -15, 10: -1}))

if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
