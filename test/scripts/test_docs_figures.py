#!/usr/bin/python3
"""Figures the manual quotes from a results folder, recomputed from that folder's runs.csv (scipy's
rank-sum test, as the paper; the local-repair share as agent repairs over all repairs), so a
statement like "p < 0.05 in 6 of 9" cannot drift from its data again. Each entry names the text
file, a pattern whose first group is the quoted figure, and how to compute it from which CSV.
"""
import csv
import glob
import os
import re
import shutil
import statistics
import subprocess
import tempfile
import unittest
from collections import defaultdict

from scipy.stats import ranksums, wilcoxon

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.realpath(os.path.join(HERE, "..", ".."))


def runs(folder):
    with open(os.path.join(ROOT, "results", folder, "runs.csv")) as f:
        return [r for r in csv.DictReader(f) if r["status"] == "ok"]


def significant(folder):
    """Failure settings (instance, failures > 0) where planner-only and GLocal differ, p < 0.05."""
    by = defaultdict(list)
    for r in runs(folder):
        by[(r["instance"], r["failures"], r["approach"])].append(int(r["makespan_ticks"]))
    settings = {(i, f) for i, f, _ in by if f != "0"}
    return sum(ranksums(by[(i, f, "planner")], by[(i, f, "glocal")]).pvalue < 0.05 for i, f in settings), len(settings)


def significant_paired(folder):
    """Failure settings where the paired difference (runs paired by seed) is significant by
    Wilcoxon's signed-rank test after Holm's correction across the settings: computed here from
    the CSV, apart from scripts/paired_stats.py."""
    by = defaultdict(dict)
    for r in runs(folder):
        by[(r["instance"], r["failures"], r["approach"])][r["seed"]] = int(r["makespan_ticks"])
    ps = []
    for i, f in sorted({(i, f) for i, f, _ in by if f != "0"}):
        x, y = by[(i, f, "planner")], by[(i, f, "glocal")]
        seeds = sorted(set(x) & set(y))
        d = [x[s] - y[s] for s in seeds]
        ps.append(wilcoxon(d, method="approx" if 0 in d else "auto").pvalue)
    m = len(ps)
    # Holm: the k-th smallest (from 0) is significant while every smaller one was and p < 0.05 / (m - k).
    count = 0
    for k, p in enumerate(sorted(ps)):
        if p >= 0.05 / (m - k):
            break
        count += 1
    return count, m


def local_share_range(folder, instances=None):
    """Min and max over the failure settings of GLocal's local-repair share [%], rounded."""
    agents, total = defaultdict(int), defaultdict(int)
    for r in runs(folder):
        if r["approach"] != "glocal" or r["failures"] == "0" or (instances and r["instance"] not in instances):
            continue
        k = (r["instance"], r["failures"])
        agents[k] += int(r["replans_agents"])
        total[k] += int(r["replans_agents"]) + int(r["replans_planner"])
    shares = [100.0 * agents[k] / total[k] for k in total]
    return "%d-%d" % (round(min(shares)), round(max(shares)))


def medians(folder):
    """{(instance, failures): (median planner, median glocal)} over the failure settings."""
    by = defaultdict(list)
    for r in runs(folder):
        by[(r["instance"], r["failures"], r["approach"])].append(int(r["makespan_ticks"]))
    return {(i, f): (statistics.median(by[(i, f, "planner")]), statistics.median(by[(i, f, "glocal")]))
            for i, f, _ in by if f != "0"}


def glocal_ahead(folder):
    """Settings where GLocal's median is lower; of those, significant; settings planner-only is
    significantly ahead."""
    by = defaultdict(list)
    for r in runs(folder):
        by[(r["instance"], r["failures"], r["approach"])].append(int(r["makespan_ticks"]))
    ahead = sig_glocal = sig_planner = 0
    for (i, f), (planner, glocal) in medians(folder).items():
        p = ranksums(by[(i, f, "planner")], by[(i, f, "glocal")]).pvalue
        ahead += glocal < planner
        sig_glocal += glocal < planner and p < 0.05
        sig_planner += planner < glocal and p < 0.05
    return ahead, sig_glocal, sig_planner


def signed(x):
    """A figure as the manual prints it: a real minus sign, a plus on positives, a half kept."""
    text = "%+.1f" % x if x != int(x) else "%+d" % x
    return text.replace("-", "\u2212")


def table_rows(text, header_start):
    """The rows (cells, stripped) of the first markdown table after the line starting `header_start`."""
    lines = text.splitlines()
    start = next(k for k, line in enumerate(lines) if line.startswith(header_start))
    rows = []
    for line in lines[start + 1:]:
        if not line.startswith("|"):
            if rows:
                break
            continue
        cells = [c.strip() for c in line.strip("|").split("|")]
        if not set(cells[0]) <= set("-"):
            rows.append(cells)
    return rows


def quoted(path, pattern):
    with open(os.path.join(ROOT, path)) as f:
        found = re.findall(pattern, f.read())
    assert len(found) == 1, "%s: %r found %d times" % (path, pattern, len(found))
    return found[0]


class DocsFigures(unittest.TestCase):
    def test_significant_settings(self):
        for path, pattern, folder in [
            ("results/paper_grid/README.md", r"significant, p < 0\.05, in (\d) of 9 settings", "paper_grid"),
            ("results/replan_cost_60/README.md", r"p < 0\.05 in (\d) of 9", "replan_cost_60"),
            ("docs/research.md", r"\(Wilcoxon rank-sum p < 0\.05\) in (\d) of 9", "regime_sweep/paper_regime_60"),
        ]:
            count, settings = significant(folder)
            self.assertEqual(settings, 9, folder)
            self.assertEqual(int(quoted(path, pattern)), count, "%s quotes a figure of %s" % (path, folder))
        for path, pattern, folder in [
            ("results/paper_grid/README.md", r"Holm's correction across the 9 settings leaves \*\*(\d) of\s+9\*\*", "paper_grid"),
            ("docs/research.md", r"signed-rank test with Holm's correction in (\d) of 9", "regime_sweep/paper_regime_60"),
        ]:
            count, settings = significant_paired(folder)
            self.assertEqual(settings, 9, folder)
            self.assertEqual(int(quoted(path, pattern)), count, "%s quotes a figure of %s" % (path, folder))

    def test_local_repair_share_of_the_first_replies_model(self):
        folder = "regime_sweep/paper_regime_60"
        self.assertEqual(quoted("config/agent.yaml", r"local repair succeeds for (\d+-\d+) %"), local_share_range(folder))
        self.assertEqual(quoted("config/agent.yaml", r"\((\d+-\d+) % on problems 1-2"), local_share_range(folder, {"1", "2"}))
        text = open(os.path.join(ROOT, "config/agent.yaml")).read()
        self.assertIn(local_share_range(folder, {"3"}) + " % on\n# problem 3", text)
        self.assertEqual(quoted("docs/research.md", r"local repair succeeds for\n(\d+–\d+) % of the failures on problems 1–2"),
                         local_share_range(folder, {"1", "2"}).replace("-", "–"))
        self.assertEqual(quoted("docs/research.md", r"on problems 1–2 and (\d+–\d+) % on problem 3"),
                         local_share_range(folder, {"3"}).replace("-", "–"))


    def test_the_measured_re_plan_cost(self):
        with open(os.path.join(ROOT, "results", "replan_cost_measured", "report.md")) as f:
            rows = table_rows(f.read(), "| tasks | agents |")
        paper = [float(r[2]) for r in rows]
        enhanced = [float(r[4]) for r in rows]
        self.assertEqual(quoted("docs/research.md", r"The paper GA takes (\S+–\S+) s on missions"),
                         "%.3f–%.3f" % (min(paper), max(paper)))
        self.assertEqual({r[3] for r in rows}, {"1"})  # "1 tick in every measured setting"
        self.assertEqual(quoted("docs/research.md", r"takes up to (\S+) s \(\d+ ticks\)"), "%.3f" % max(enhanced))
        self.assertEqual(int(quoted("docs/research.md", r"takes up to \S+ s \((\d+) ticks\)")),
                         max(int(r[5]) for r in rows))

    def test_no_task_done_twice(self):
        sizes = {"1": 50, "2": 100, "3": 150}  # the paper missions' tasks
        ok = repeated = 0
        for path in glob.glob(os.path.join(ROOT, "results", "**", "runs.csv"), recursive=True):
            with open(path) as f:
                for r in csv.DictReader(f):
                    if r.get("status") != "ok" or "executions" not in r:
                        continue
                    ok += 1
                    repeated += int(r["executions"]) != sizes[r["instance"]]
        self.assertEqual(repeated, 0)
        self.assertEqual(quoted("docs/research.md", r"None of the ([\d,]+)\s+successful runs").replace(",", ""), str(ok))

    def test_reproducing_the_paper_summary(self):
        ahead, _, _ = glocal_ahead("replan_cost_60")
        self.assertEqual(int(quoted("docs/research.md", r"at 60 ticks per re-plan GLocal wins in (\d) of 9 failure")), ahead)
        self.assertEqual(quoted("docs/research.md", r"and for (\d+–\d+) % under the first-replies rule"),
                         local_share_range("first_replies").replace("-", "–"))

    def test_the_paper_regime_paragraph(self):
        folder = "regime_sweep/paper_regime_60"
        ahead, _, _ = glocal_ahead(folder)
        self.assertEqual(int(quoted("docs/research.md", r"GLocal has the lower median in\n(\d) of 9 failure settings")), ahead)
        diffs = [planner - glocal for planner, glocal in medians(folder).values()]
        self.assertEqual(quoted("docs/research.md", r"\(planner − GLocal from (\S+ to \S+) ticks\)"),
                         "%s to %s" % (signed(min(diffs)), signed(max(diffs))))
        ahead, sig_glocal, sig_planner = glocal_ahead("regime_sweep/paper_regime_40")
        self.assertEqual(quoted("docs/research.md", r"GLocal is ahead in (\d of 9, significantly so in \d)"),
                         "%d of 9, significantly so in %d" % (ahead, sig_glocal))
        self.assertEqual(quoted("docs/research.md", r"planner-only significantly in (\w+)"), {1: "one", 2: "two"}.get(sig_planner))

    def test_the_results_readmes(self):
        def diff_range(folder):
            d = [planner - glocal for planner, glocal in medians(folder).values()]
            return "%s to %s" % (signed(min(d)), signed(max(d)))

        def lower(folder, approach):
            m = medians(folder).values()
            return sum((p < g) if approach == "planner" else (g < p) for p, g in m)

        def all_local(folder):
            return local_share_range(folder) == "100-100"

        self.assertEqual(quoted("results/paper_grid/README.md", r"median planner − GLocal from (\S+ to \S+) ticks"),
                         diff_range("paper_grid"))
        self.assertIn("the *lower* makespan here** in every setting", open(os.path.join(ROOT, "results/paper_grid/README.md")).read())
        self.assertEqual(lower("paper_grid", "planner"), 9)
        self.assertTrue(all_local("paper_grid"))
        self.assertEqual(quoted("results/replan_cost_60/README.md", r"planner − GLocal from (\S+ to \S+) ticks"),
                         diff_range("replan_cost_60"))
        self.assertEqual(int(quoted("results/replan_cost_60/README.md", r"lower median makespan in (\d) of 9")),
                         lower("replan_cost_60", "glocal"))
        self.assertTrue(all_local("replan_cost_60"))
        self.assertEqual(quoted("results/first_replies/README.md", r"planner − GLocal from (\S+ to \S+) ticks"),
                         diff_range("first_replies"))
        self.assertEqual(int(quoted("results/first_replies/README.md", r"planner-only has the lower median in (\d) of 9")),
                         lower("first_replies", "planner"))
        self.assertEqual(quoted("results/first_replies/README.md", r"succeeds for (\d+–\d+) % of the failures"),
                         local_share_range("first_replies").replace("-", "–"))


class RegimeReport(unittest.TestCase):
    """results/regime_sweep/report.md is scripts/regime_analysis.py's output from the committed runs,
    and docs/research.md quotes it."""

    @classmethod
    def setUpClass(cls):
        sweep = os.path.join(ROOT, "results", "regime_sweep")
        cls.tmp = tempfile.mkdtemp(prefix="glocal_regime_")
        for sub in os.listdir(sweep):
            csv_path = os.path.join(sweep, sub, "runs.csv")
            if os.path.isfile(csv_path) and (sub == "deterministic" or sub.startswith("realtime")):
                os.makedirs(os.path.join(cls.tmp, sub))
                shutil.copy(csv_path, os.path.join(cls.tmp, sub, "runs.csv"))
        env = dict(os.environ, MPLBACKEND="Agg")
        subprocess.run(["/usr/bin/python3", os.path.join(ROOT, "scripts", "regime_analysis.py"), cls.tmp], check=True,
                       stdout=subprocess.DEVNULL, env=env)
        with open(os.path.join(cls.tmp, "report.md")) as f:
            cls.report = f.read()
        with open(os.path.join(ROOT, "docs", "research.md")) as f:
            cls.research = f.read()

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp)

    def test_the_committed_report_is_what_the_runs_give(self):
        with open(os.path.join(ROOT, "results", "regime_sweep", "report.md")) as f:
            self.assertEqual(f.read(), self.report)

    def test_the_break_even_table(self):
        report = table_rows(self.report, "| problem | full | partial |")
        docs = table_rows(self.research, "| problem | full failures | partial failures |")
        self.assertEqual(len(docs), len(report))
        for mine, theirs in zip(docs, report):
            self.assertEqual([c.split(" ")[0] for c in mine[1:]], theirs[1:], mine)

    def test_the_break_even_intervals(self):
        report = table_rows(self.report, "| problem | tasks | full | partial |")
        docs = table_rows(self.research, "| problem | full failures | partial failures |")
        self.assertEqual(len(docs), len(report))
        for mine, theirs in zip(docs, report):
            self.assertEqual(mine[0], "%s (%s tasks)" % (theirs[0], theirs[1]))
            self.assertEqual([c.replace(" ticks", "") for c in mine[1:]], theirs[2:], mine)

    def test_the_excluded_runs(self):
        ok, bad = re.search(r"^(\d+) runs ok, (\d+) not ok", self.report, re.M).groups()
        self.assertEqual(quoted("docs/research.md", r"so the comparisons are paired\. (\d+) of the"), bad)
        self.assertEqual(quoted("docs/research.md", r"of the (\d+,\d+) runs are excluded").replace(",", ""),
                         str(int(ok) + int(bad)))

    def test_the_adaptive_paragraph(self):
        achieved, total = re.search(r"Adaptive achieves (\d+) of (\d+) cells", self.report).groups()
        missed, worse = re.search(r"Of the (\d+) missed, (\d+) are significantly worse", self.report).groups()
        worst = re.search(r"worst: [^:]+: (\+\d+)\)", self.report).group(1)
        self.assertEqual(quoted("docs/research.md", r"it achieves \*\*(\d+ of \d+) cells\*\*"), "%s of %s" % (achieved, total))
        self.assertEqual(quoted("docs/research.md", r"Of the (\d+ it misses, \d+) are\nsignificantly worse"),
                         "%s it misses, %s" % (missed, worse))
        self.assertEqual(quoted("docs/research.md", r"the largest is (\+\d+) ticks"), worst)
        oracle = re.search(r"reaches the oracle's in (\d+ of \d+) cells\. In the (\d+) cells where planner-only and "
                           r"GLocal differ significantly \(rank-sum p < 0\.05\), adaptive is no worse than the better of "
                           r"the two in (\d+)\.", self.report).groups()
        self.assertEqual(quoted("docs/research.md", r"its median reaches the oracle's in (\d+ of \d+) cells"), oracle[0])
        self.assertEqual(quoted("docs/research.md", r"in the (\d+) cells\nwhere planner-only and GLocal differ"), oracle[1])
        self.assertEqual(quoted("docs/research.md", r"it is no worse than the\nbetter of the two in (\d+)\."), oracle[2])

    def test_agents_only_against_planner_only_at_the_cheapest_re_plan(self):
        rows = table_rows(self.report, "### Median makespan")
        ratios = defaultdict(list)  # problem -> agents / planner, cost 2, each kind
        for r in rows:
            if r[2] == "2":
                ratios[r[0]].append(float(r[5]) / float(r[3]))
        small = ratios["1"] + ratios["2"]
        self.assertEqual(quoted("docs/research.md", r"its makespans run (\S+)×\n\(problems 1–2\)"),
                         "%.1f–%.1f" % (min(small), max(small)))
        self.assertEqual(quoted("docs/research.md", r"to (\S+)× \(problem 3\)"),
                         "%.1f–%.1f" % (min(ratios["3"]), max(ratios["3"])))

    def test_the_real_time_counts(self):
        counts = re.findall(r"## Real-time re-plan model: (\w+)[\s\S]*?Lowest median per cell: planner (\d+), glocal "
                            r"(\d+), agents \d+, adaptive (\d+)", self.report)
        by = {name: (p, g, a) for name, p, g, a in counts}
        for name, label in (("realtime_50hz", "50 Hz"), ("realtime_500hz", "500 Hz")):
            p, g, a = by[name]
            self.assertIn("at %s" % label, self.research)
            found = re.findall(r"at %s \(≈\d+ ticks(?:\s+per\s+re-plan)?\) planner (\d+), GLocal (\d+),\s+adaptive (\d+)"
                               % re.escape(label), self.research)
            self.assertEqual(found, [(p, g, a)], label)


if __name__ == "__main__":
    unittest.main()
