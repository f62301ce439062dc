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
        with open(os.path.join(ROOT, "results", "replan_cost_measured", "report.md")) as f:
            report = f.read()
        overhead = re.search(r"median (\S+) s over \d+ re-plans", report).group(1)
        below = re.search(r"(\d+ of \d+) measured costs lie below", report).group(1)
        self.assertEqual(quoted("docs/research.md", r"The ROS path adds about (\S+) s"), overhead)
        self.assertEqual(quoted("docs/research.md", r"the enhanced planner's, (\d+ of \d+) — lies below"), below)

    def test_no_task_done_twice(self):
        import yaml
        sizes = {}  # instance -> its mission's tasks (benchmarks/missions holds every mission a study ran)
        for path in glob.glob(os.path.join(ROOT, "benchmarks", "missions", "problem_*.yaml")):
            with open(path) as f:
                mission = yaml.load(f, Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))
            sizes[os.path.basename(path)[len("problem_"):-len(".yaml")]] = len(mission["tasks"])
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

    def test_the_scale_table(self):
        """docs/scale.md's transport table is the one benchmark_scale.py prints from the committed CSV."""
        table = subprocess.run(["/usr/bin/python3", os.path.join(ROOT, "scripts", "benchmark_scale.py"), "--table-from",
                                os.path.join(ROOT, "results", "scale", "scale.csv")],
                               capture_output=True, text=True, check=True).stdout.strip()
        self.assertGreater(table.count("\n"), 5)
        with open(os.path.join(ROOT, "docs", "scale.md")) as f:
            self.assertIn(table, f.read())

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
            if os.path.isfile(csv_path) and (sub == "deterministic" or sub.startswith(("realtime", "lookahead"))):
                os.makedirs(os.path.join(cls.tmp, sub))
                shutil.copy(csv_path, os.path.join(cls.tmp, sub, "runs.csv"))
                if os.path.isfile(os.path.join(sweep, sub, "params.yaml")):
                    shutil.copy(os.path.join(sweep, sub, "params.yaml"), os.path.join(cls.tmp, sub))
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

    def test_the_lookahead_table(self):
        docs = {r[0]: r[1:] for r in table_rows(self.research, "| rule | significant cells reached |")}
        for label, row in (("adaptive", "`latency` (default)"), ("lookahead", "`lookahead`"),
                           ("lookahead_bound", "`lookahead`, planner's seed"),
                           ("lookahead_last", "`lookahead_last` (told the failures)")):
            reached = re.search(r"In the (\d+) cells where planner-only and GLocal differ significantly \(rank-sum "
                                r"p < 0\.05\), %s is no worse than the better of the two in (\d+)\." % label, self.report)
            misses = re.search(r"%s is no worse than the better of the two in \d+\.\nThose it misses, by failures: "
                               r"(\d+) with 1, (\d+) with 2, (\d+) with 3\.\nRun by run [^\n]* runs in (\d+ of \d+) runs "
                               r"with 1 failure, (\d+ of \d+) runs with 2 failures, (\d+ of \d+) runs with 3 failures\."
                               % label, self.report)
            self.assertIsNotNone(misses, label)
            self.assertEqual(docs[row], ["%s of %s" % (reached.group(2), reached.group(1)), " / ".join(misses.groups()[:3])]
                             + list(misses.groups()[3:]), label)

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


class SizeStudyAndCalibrations(unittest.TestCase):
    """results/size_study/report.md and results/calibration/*/report.md are their scripts' output
    from the committed runs, and docs/research.md quotes them."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="glocal_size_")
        study = os.path.join(ROOT, "results", "size_study")
        for sub in ("deterministic", "append", "live"):
            if os.path.isfile(os.path.join(study, sub, "runs.csv")):
                os.makedirs(os.path.join(cls.tmp, "size_study", sub))
                shutil.copy(os.path.join(study, sub, "runs.csv"), os.path.join(cls.tmp, "size_study", sub, "runs.csv"))
        env = dict(os.environ, MPLBACKEND="Agg")
        subprocess.run(["/usr/bin/python3", os.path.join(ROOT, "scripts", "size_study.py"),
                        os.path.join(cls.tmp, "size_study")], check=True, stdout=subprocess.DEVNULL, env=env)
        with open(os.path.join(cls.tmp, "size_study", "report.md")) as f:
            cls.report = f.read()
        with open(os.path.join(ROOT, "docs", "research.md")) as f:
            cls.research = f.read()

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp)

    def test_the_committed_size_report_is_what_the_runs_give(self):
        with open(os.path.join(ROOT, "results", "size_study", "report.md")) as f:
            committed = f.read()
        # The first line names the folder it was run on.
        self.assertEqual(committed.split("\n")[3:], self.report.split("\n")[3:])

    def test_the_break_even_by_size_table(self):
        report = {(r[0], r[2]): (r[4], r[5]) for r in table_rows(self.report, "| tasks | missions | kind | runs per cost |")}
        docs = table_rows(self.research, "| tasks | full failures | partial failures |")
        self.assertEqual(len(docs), len({t for t, _ in report}))
        for row in docs:
            for kind, cell in zip(("full", "partial"), row[1:3]):
                point, ci = report[(row[0], kind)]
                self.assertEqual(cell, "%s %s" % (point, ci), row)

    def test_the_trend(self):
        for kind in ("full", "partial"):
            rho = re.search(r"%s failures: Spearman's ρ = (\S+) over (\d+) missions \(p = (\S+)\)" % kind, self.report)
            self.assertIsNotNone(rho, kind)
            self.assertIn("ρ = %s over %s missions (p = %s)" % rho.groups(), self.research.replace("\n", " "), kind)

    def test_the_paired_counts_and_the_largest_missions(self):
        counts = re.findall(r"#### Re-plan cost (\d+) ticks, (\w+) failures[\s\S]*?GLocal ahead in (\d+) of (\d+) settings, "
                            r"planner-only in (\d+)\.", self.report)
        by = {(c, k): (g, n, p) for c, k, g, n, p in counts}
        text = re.sub(r"\s+", " ", self.research)
        self.assertEqual(by[("5", "full")][2], by[("5", "partial")][2])
        self.assertIn("planner-only is significantly ahead in %s of %s (size, failures) settings for each kind and GLocal "
                      "in %s" % (by[("5", "full")][2], by[("5", "full")][1], {"0": "none"}.get(by[("5", "full")][0])), text)
        self.assertIn("GLocal is ahead in %s (full) and %s (partial) of %s, planner-only in %s each" % (
            by[("60", "full")][0], by[("60", "partial")][0], by[("60", "full")][1], by[("60", "full")][2]), text)
        section = self.report[self.report.index("#### Re-plan cost 60 ticks, full"):self.report.index("## Ablations")]
        gaps = [-int(r[6]) for r in re.findall(r"^\| 1000 \|(.*)$", section, re.M) for r in [r.split("|")]]
        self.assertIn("every 1000-task setting (by %d–%d ticks)" % (min(gaps), max(gaps)), text)

    def test_the_ablations(self):
        text = re.sub(r"\s+", " ", self.research)
        ablations = self.report[self.report.index("## Ablations"):]

        def break_even(variant, tasks, kind="full"):
            table = self.report if variant is None else ablations[ablations.index("\n**%s**\n" % variant):]
            rows = table_rows(table, "| tasks | missions | kind | runs per cost |")
            return next(r[4] for r in rows if r[0] == str(tasks) and r[2] == kind)

        for variant, quoted_text in (("append", "the break-even rises from %s to %s ticks at 50 tasks, from %s to %s "
                                                "at 100 and from %s to %s at 150 (full failures)"),
                                     ("live", "(full failures: %s to %s ticks at 50 tasks, %s to %s at 100, %s to %s "
                                              "at 150)")):
            values = [v for t in (50, 100, 150) for v in (break_even(None, t), break_even(variant, t))]
            self.assertIn(quoted_text % tuple(values), text, variant)
        deltas = {(r[0], r[1], r[2]): r[7] for r in table_rows(ablations, "| variant | tasks | kind |")}
        self.assertIn("+22 ticks at 50 tasks, +57 at 100, +90 at 150, +211 at 300, +838 at 1000", text)
        self.assertEqual([deltas[("append", str(t), "full")] for t in (50, 100, 150, 300, 1000)],
                         ["+22", "+57", "+90", "+211", "+838"])
        self.assertEqual({deltas[("live", str(t), k)] for t in (50, 100, 150, 300, 1000) for k in ("full", "partial")}, {"+0"})

    def test_the_first_replies_calibration(self):
        with open(os.path.join(ROOT, "results", "calibration", "first_replies", "report.md")) as f:
            report = f.read()
        rows = table_rows(report, "| seeded_check_s |")
        best = min(rows, key=lambda r: float(r[3]))
        inside = max(int(r[2].split(" ")[0]) for r in rows)
        text = re.sub(r"\s+", " ", self.research)
        self.assertIn("The smallest objective is at %s s (%s; %s settings inside), the default" % (best[0], best[3], best[2]),
                      text)
        self.assertIn("No swept value puts more than %d of the 9 settings inside" % inside, text)
        with open(os.path.join(ROOT, "config", "agent.yaml")) as f:
            self.assertIn("seeded_check_s: %s\n" % best[0], f.read())

    def test_the_adaptive_factor_calibration(self):
        with open(os.path.join(ROOT, "results", "calibration", "adaptive_factor", "report.md")) as f:
            report = f.read()
        rows = table_rows(report, "| strategy_planner_factor | cells meeting the goal | total shortfall [ticks] | largest")
        text = re.sub(r"\s+", " ", self.research)
        self.assertIn("Factors %s meet the goal in %s of the %s cells, with total shortfalls of %s ticks" % (
            " / ".join(r[0] for r in rows), " / ".join(r[1].split(" ")[0] for r in rows), rows[0][1].split(" ")[-1],
            " / ".join(r[2] for r in rows)), text)
        by = {r[0]: r for r in rows}
        self.assertEqual(min(rows, key=lambda r: float(r[2]))[0], "1.25")
        self.assertIn("(its largest miss %s ticks against %s)" % (by["1.5"][3], by["1.25"][3]), text)
        held = table_rows(report[report.index("Held out"):], "| strategy_planner_factor |")
        held = {r[0].split(" ")[0]: r for r in held}
        self.assertIn("1.25 meets the goal in %s cells (shortfall %s ticks) and 1.5 in %s (%s)" % (
            held["1.25"][1], held["1.25"][2], held["1.5"][1], held["1.5"][2]), text)
        with open(os.path.join(ROOT, "config", "agent.yaml")) as f:
            self.assertIn("strategy_planner_factor: 1.25\n", f.read())

    def test_the_calibration_reports_are_what_the_runs_give(self):
        for name in ("first_replies", "adaptive_factor"):
            folder = os.path.join(ROOT, "results", "calibration", name)
            if not os.path.isdir(folder):
                self.fail("no results/calibration/%s" % name)
            copy = os.path.join(self.tmp, name)
            shutil.copytree(folder, copy, ignore=shutil.ignore_patterns("results", "logs", "report.md"))
            subprocess.run(["/usr/bin/python3", os.path.join(ROOT, "scripts", "calibrate.py"), "report", copy],
                           check=True, stdout=subprocess.DEVNULL)
            with open(os.path.join(copy, "report.md")) as a, open(os.path.join(folder, "report.md")) as b:
                self.assertEqual(a.read(), b.read(), name)


if __name__ == "__main__":
    unittest.main()
