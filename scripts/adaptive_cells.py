#!/usr/bin/python3
"""adaptive_cells.py: the adaptive approach's goal, cell by cell (a module: scripts/regime_analysis.py
uses it). In a (problem, failures, kind, re-plan cost) cell adaptive's median must be no worse than
the better of planner-only's and GLocal's; the oracle (per run the better of the two, same seed) is the
bound beside it. The runs are indexed as regime_analysis.index builds them:
(instance, kind, cost, approach) -> {(failures, run): makespan}.
"""
import statistics
from collections import defaultdict

from scipy.stats import ranksums

def goal_cells(g, strategy_g, instances, fails, kinds, costs, label, lines):
    """The adaptive goal per (problem, failures, kind, cost) cell for the adaptive runs indexed in
    `strategy_g` (approach adaptive), against planner-only and GLocal in `g`; appends the table and
    its counts to `lines` and returns (cells achieved, cells)."""
    lines += ["A cell is achieved when %s's median is no worse than min(median planner, median glocal). "
              "p: Wilcoxon rank-sum, two-sided." % label, "",
              "| problem | failures | kind | cost | %s | planner | glocal | oracle | achieved | p vs planner | p vs glocal |"
              % label, "|---|---|---|---|---|---|---|---|---|---|---|"]
    achieved = total = 0
    misses = []
    worse_sig = better_both = 0  # misses significantly worse than the better one; cells beating both
    at_oracle = decided = decided_ok = 0  # cells at the oracle; cells where planner and GLocal differ (p < 0.05)
    decided_misses = []
    per_run = defaultdict(lambda: [0, 0])  # failures -> [runs no worse than the run's better one, runs]
    for i in instances:
        for f in fails:
            for k in kinds:
                for c in costs:
                    v = {a: [m for (ff, _), m in g.get((i, k, c, a), {}).items() if ff == f] for a in ("planner", "glocal")}
                    v["adaptive"] = [m for (ff, _), m in strategy_g.get((i, k, c, "adaptive"), {}).items() if ff == f]
                    if not (v["adaptive"] and v["planner"] and v["glocal"]):
                        continue
                    med = {a: statistics.median(v[a]) for a in ("adaptive", "planner", "glocal")}
                    ok = med["adaptive"] <= min(med["planner"], med["glocal"])
                    # The oracle: per run, the better of planner-only and GLocal (same seed).
                    gp, gg = g[(i, k, c, "planner")], g[(i, k, c, "glocal")]
                    oracle = statistics.median(min(gp[key], gg[key]) for key in gp if key in gg and key[0] == f)
                    at_oracle += med["adaptive"] <= oracle
                    if ranksums(v["planner"], v["glocal"]).pvalue < 0.05:
                        decided += 1
                        decided_ok += ok
                        if not ok:
                            decided_misses.append((i, f, k, c))
                    achieved += ok
                    total += 1
                    mine = strategy_g[(i, k, c, "adaptive")]
                    for key in mine:
                        if key[0] == f and key in gp and key in gg:
                            per_run[f][0] += mine[key] <= min(gp[key], gg[key])
                            per_run[f][1] += 1
                    p_planner = ranksums(v["adaptive"], v["planner"]).pvalue
                    p_glocal = ranksums(v["adaptive"], v["glocal"]).pvalue
                    if not ok:
                        misses.append((i, f, k, c, med["adaptive"] - min(med["planner"], med["glocal"])))
                        better = "planner" if med["planner"] <= med["glocal"] else "glocal"
                        worse_sig += (p_planner if better == "planner" else p_glocal) < 0.05
                    better_both += (med["adaptive"] < min(med["planner"], med["glocal"]) and p_planner < 0.05 and
                                    p_glocal < 0.05)
                    lines.append("| %d | %d | %s | %d | %.0f | %.0f | %.0f | %.0f | %s | %.2g | %.2g |" % (
                        i, f, k, c, med["adaptive"], med["planner"], med["glocal"], oracle, "yes" if ok else "**no**",
                        p_planner, p_glocal))
    lines += ["", "**%s achieves %d of %d cells.**" % (label[0].upper() + label[1:], achieved, total),
              "Of the %d missed, %d are significantly worse (p < 0.05) than the better of the two; in %d cell(s) "
              "%s is significantly better than both." % (total - achieved, worse_sig, better_both, label)]
    if misses:
        worst = max(misses, key=lambda m: m[4])
        lines.append("Missed by %s ticks (median; worst: problem %d, %d failures, %s, cost %d: +%.0f)." % (
            ", ".join("%+.0f" % m[4] for m in sorted(misses, key=lambda m: -m[4])[:12]) +
            (" …" if len(misses) > 12 else ""), worst[0], worst[1], worst[2], worst[3], worst[4]))
    lines.append("The oracle column: per run, the better of planner-only and GLocal (the same seed), a bound no "
                 "strategy that chooses at the failure tick can always reach; %s's median reaches the oracle's "
                 "in %d of %d cells. In the %d cells where planner-only and GLocal differ significantly (rank-sum "
                 "p < 0.05), %s is no worse than the better of the two in %d." % (
                     label, at_oracle, total, decided, label, decided_ok))
    if decided_misses:
        by_failures = defaultdict(int)
        for m in decided_misses:
            by_failures[m[1]] += 1
        lines.append("Those it misses, by failures: %s." % ", ".join(
            "%d with %d" % (by_failures[f], f) for f in sorted(by_failures)))
    lines.append("Run by run (the same seed: the same mission until the first failure), its makespan is no worse "
                 "than the better of the planner-only and GLocal runs in %s." % ", ".join(
                     "%d of %d runs with %d failure%s" % (per_run[f][0], per_run[f][1], f, "" if f == 1 else "s")
                     for f in sorted(per_run)))
    return achieved, total


if __name__ == "__main__":
    import sys

    if sys.argv[1:] in (["-h"], ["--help"]):
        print(__doc__.strip())
        sys.exit(0)
    sys.exit("usage: adaptive_cells.py is a module (scripts/regime_analysis.py uses it); --help says what it computes")
