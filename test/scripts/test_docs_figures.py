#!/usr/bin/python3
"""Figures the manual quotes from a results folder, recomputed from that folder's runs.csv (scipy's
rank-sum test, as the paper; the local-repair share as agent repairs over all repairs), so a
statement like "p < 0.05 in 6 of 9" cannot drift from its data again. Each entry names the text
file, a pattern whose first group is the quoted figure, and how to compute it from which CSV.
"""
import csv
import os
import re
import unittest
from collections import defaultdict

from scipy.stats import ranksums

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


if __name__ == "__main__":
    unittest.main()
