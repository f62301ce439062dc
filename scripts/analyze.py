#!/usr/bin/python3
"""Rebuild the report and figures of a benchmark grid from DIR/runs.csv alone.

  scripts/analyze.py DIR   ->  DIR/report.md, DIR/fig_makespan.png, DIR/fig_distribution.png,
                                DIR/fig_replans.png

Statistics as in the paper (section VII): medians and means per setting, the Wilcoxon rank-sum
test between the planner-only and the GLocal makespans (Table I), and the share of failures
repaired locally by the agents vs by the planner (Fig. 6). Beside the paper's test, what the
pairing of runs by seed allows (scripts/paired_stats.py): Wilcoxon's signed-rank test, Holm's
correction across the table, Cliff's delta and the median paired difference with a bootstrap 95 %
interval.
"""
import csv
import os
import statistics
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from scipy.stats import ranksums  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import paired_stats  # noqa: E402

# The paper's Table I (Wilcoxon rank-sum p-values, planner vs hybrid) and Fig. 6 range.
PAPER_P = {(1, 1): 1.3e-6, (1, 2): 1.2e-8, (1, 3): 6.1e-10, (2, 1): 2.3e-8, (2, 2): 1.4e-8, (2, 3): 2.1e-10,
           (3, 1): 6.5e-7, (3, 2): 6.6e-11, (3, 3): 3.3e-11}
PAPER_LOCAL_SHARE = "67-88 %"
APPROACHES = ("planner", "glocal")
COLORS = {"planner": "tab:red", "glocal": "tab:blue"}


def load(path):
    rows = []
    with open(path) as f:
        for r in csv.DictReader(f):
            rows.append(r)
    return rows


def ok_rows(rows):
    out = []
    for r in rows:
        if r["status"] != "ok":
            continue
        out.append(dict(instance=int(r["instance"]), failures=int(r["failures"]), approach=r["approach"],
                        run=int(r["run"]), seed=int(r["seed"]), makespan=int(r["makespan_ticks"]), planner=int(r["replans_planner"]),
                        agents=int(r["replans_agents"]), executions=int(r["executions"]),
                        wall=float(r["wall_time_s"])))
    return out


def group(rows):
    g = defaultdict(list)
    for r in rows:
        g[(r["instance"], r["failures"], r["approach"])].append(r)
    return g


def p_values(g, instances, failures):
    """(instance, failures) -> rank-sum p-value planner vs glocal (None when a side is empty)."""
    out = {}
    for i in instances:
        for f in failures:
            a = [r["makespan"] for r in g.get((i, f, "planner"), [])]
            b = [r["makespan"] for r in g.get((i, f, "glocal"), [])]
            out[(i, f)] = ranksums(a, b).pvalue if a and b else None
    return out


def paired_comparisons(g, instances, failures):
    """(instance, failures) -> paired_stats.compare(planner, glocal) over the seeds both have,
    with `holm`: the signed-rank p adjusted across every setting of the table."""
    out = {}
    for i in instances:
        for f in failures:
            x, y = paired_stats.pair_by_seed(g.get((i, f, "planner"), []), g.get((i, f, "glocal"), []))
            if x:
                out[(i, f)] = paired_stats.compare(x, y)
    keys = sorted(out)
    for k, adjusted in zip(keys, paired_stats.holm([out[k]["signed_rank_p"] for k in keys])):
        out[k]["holm"] = adjusted
    return out


def paired_lines(paired, instances, fs):
    lines = ["", "## Paired over seeds: signed-rank test, Holm, effect sizes (planner vs GLocal)", "",
             "Runs with the same seed are paired. p: Wilcoxon signed-rank on the paired makespans; Holm: "
             "adjusted across the %d settings of this table; δ: Cliff's delta, planner against GLocal "
             "(> 0: the planner's makespans are the larger); Δ: the median paired difference planner − "
             "GLocal [ticks] with its bootstrap 95 %% interval (%d resamples, seed %d)." % (
                 len(paired), paired_stats.BOOTSTRAP_RESAMPLES, paired_stats.BOOTSTRAP_SEED), "",
             "| instance | failures | pairs | p (signed-rank) | Holm | p (rank-sum) | δ | Δ | 95 % interval |",
             "|---|---|---|---|---|---|---|---|---|"]
    significant = 0
    for i in instances:
        for f in fs:
            c = paired.get((i, f))
            if c is None:
                continue
            significant += c["holm"] is not None and c["holm"] < 0.05
            lo, hi = c["median_difference_ci"]
            lines.append("| %d | %d | %d | %s | %s | %s | %+.2f | %+.0f | [%+.0f, %+.0f] |" % (
                i, f, c["n"], fmt_p(c["signed_rank_p"]), fmt_p(c["holm"]), fmt_p(c["rank_sum_p"]),
                c["cliffs_delta"], c["median_difference"], lo, hi))
    lines += ["", "Significant after Holm (p < 0.05): %d of %d settings." % (significant, len(paired))]
    return lines


def repair_shares(g, instances, failures):
    """(instance, failures) -> (agents, planner) repairs summed over the GLocal runs."""
    out = {}
    for i in instances:
        for f in failures:
            runs = g.get((i, f, "glocal"), [])
            out[(i, f)] = (sum(r["agents"] for r in runs), sum(r["planner"] for r in runs))
    return out


def fmt_p(p):
    return "–" if p is None else ("%.1e" % p)


def fig_makespan(g, instances, failures, path):
    fig, axes = plt.subplots(1, len(instances), figsize=(4.2 * len(instances), 3.6), squeeze=False)
    for ax, i in zip(axes[0], instances):
        for a in APPROACHES:
            xs, means, sds = [], [], []
            for f in failures:
                v = [r["makespan"] for r in g.get((i, f, a), [])]
                if v:
                    xs.append(f)
                    means.append(statistics.mean(v))
                    sds.append(statistics.stdev(v) if len(v) > 1 else 0.0)
            ax.errorbar(xs, means, yerr=sds, marker="o", capsize=3, label=a, color=COLORS[a])
        ax.set_title("problem instance %d" % i)
        ax.set_xlabel("failures")
        ax.set_xticks(failures)
        ax.set_ylabel("mean makespan [ticks]")
        ax.grid(alpha=0.3)
        ax.legend()
    fig.suptitle("Makespan per setting (mean ± sd)  — cf. paper Fig. 4")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def fig_distribution(g, instances, failures, path):
    fs = [f for f in failures if f > 0] or failures
    fig, axes = plt.subplots(len(instances), len(fs), figsize=(3.4 * len(fs), 3.0 * len(instances)), squeeze=False)
    for row, i in enumerate(instances):
        for col, f in enumerate(fs):
            ax = axes[row][col]
            data = [[r["makespan"] for r in g.get((i, f, a), [])] for a in APPROACHES]
            for k, (a, v) in enumerate(zip(APPROACHES, data)):
                if not v:
                    continue
                ax.scatter([k + 1 + (j % 7 - 3) * 0.03 for j in range(len(v))], v, s=10, alpha=0.6, color=COLORS[a])
                ax.axhline(statistics.median(v), color=COLORS[a], linestyle="--", linewidth=1,
                           label="median %s" % a)
            if any(data):
                ax.boxplot([v if v else [float("nan")] for v in data], widths=0.5, showfliers=False)
            ax.set_xticks([1, 2])
            ax.set_xticklabels(APPROACHES)
            ax.set_title("instance %d, %d failure%s" % (i, f, "" if f == 1 else "s"), fontsize=9)
            ax.set_ylabel("makespan [ticks]", fontsize=8)
            ax.tick_params(labelsize=8)
    fig.suptitle("Makespan distributions, dashed = medians — cf. paper Fig. 5")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def fig_replans(shares, instances, failures, path):
    fs = [f for f in failures if f > 0]
    fig, axes = plt.subplots(1, len(instances), figsize=(4.0 * len(instances), 3.4), squeeze=False)
    for ax, i in zip(axes[0], instances):
        agent_share, planner_share = [], []
        for f in fs:
            a, p = shares[(i, f)]
            total = a + p
            agent_share.append(a / total if total else 0.0)
            planner_share.append(p / total if total else 0.0)
        ax.bar([str(f) for f in fs], agent_share, label="agents (local)", color="tab:blue")
        ax.bar([str(f) for f in fs], planner_share, bottom=agent_share, label="planner", color="tab:red")
        ax.set_ylim(0, 1)
        ax.set_title("problem instance %d" % i)
        ax.set_xlabel("failures")
        ax.set_ylabel("share of re-plans")
        ax.legend(loc="lower right", fontsize=8)
    fig.suptitle("GLocal: normalized cumulative re-plans by agents vs planner — cf. paper Fig. 6")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def report(out_dir, rows, okr, g, instances, failures, pv, shares):
    lines = ["# Benchmark report", ""]
    total_wall = sum(float(r["wall_time_s"] or 0) for r in rows)
    failed = [r for r in rows if r["status"] != "ok"]
    lines += ["%d runs in `runs.csv`: %d ok, %d failed; summed run wall time %.0f s." % (
        len(rows), len(okr), len(failed), total_wall), ""]
    lines += ["## Makespan per setting [ticks]", "",
              "| instance | failures | approach | runs | median | mean | sd | min | max | executions (mean) |",
              "|---|---|---|---|---|---|---|---|---|---|"]
    for i in instances:
        for f in failures:
            for a in APPROACHES:
                v = [r["makespan"] for r in g.get((i, f, a), [])]
                if not v:
                    continue
                ex = statistics.mean(r["executions"] for r in g[(i, f, a)])
                lines.append("| %d | %d | %s | %d | %.0f | %.1f | %.1f | %d | %d | %.1f |" % (
                    i, f, a, len(v), statistics.median(v), statistics.mean(v),
                    statistics.stdev(v) if len(v) > 1 else 0.0, min(v), max(v), ex))
    fs = [f for f in failures if f > 0]
    lines += ["", "## Wilcoxon rank-sum test, planner vs GLocal (cf. paper Table I)", ""]
    lines.append("| | " + " | ".join("P%d, %d failure%s" % (i, f, "" if f == 1 else "s") for i in instances for f in fs) + " |")
    lines.append("|---|" + "---|" * (len(instances) * len(fs)))
    lines.append("| p-value (ours) | " + " | ".join(fmt_p(pv[(i, f)]) for i in instances for f in fs) + " |")
    lines.append("| p-value (paper) | " + " | ".join(fmt_p(PAPER_P.get((i, f))) for i in instances for f in fs) + " |")
    lines.append("| median planner − GLocal (ours) | " + " | ".join(
        "%+.0f" % (statistics.median([r["makespan"] for r in g[(i, f, "planner")]]) -
                   statistics.median([r["makespan"] for r in g[(i, f, "glocal")]]))
        if g.get((i, f, "planner")) and g.get((i, f, "glocal")) else "–" for i in instances for f in fs) + " |")
    lines += paired_lines(paired_comparisons(g, instances, fs), instances, fs)
    lines += ["", "## Failures repaired locally (GLocal runs; cf. paper Fig. 6: %s locally)" % PAPER_LOCAL_SHARE, "",
              "| instance | failures | by agents | by planner | local share |", "|---|---|---|---|---|"]
    for i in instances:
        for f in fs:
            a, p = shares[(i, f)]
            lines.append("| %d | %d | %d | %d | %s |" % (i, f, a, p, "%.0f %%" % (100.0 * a / (a + p)) if a + p else "–"))
    if failed:
        lines += ["", "## Failed runs", "", "| instance | failures | approach | run | seed | status |", "|---|---|---|---|---|---|"]
        for r in failed:
            lines.append("| %s | %s | %s | %s | %s | %s |" % (r["instance"], r["failures"], r["approach"], r["run"],
                                                               r["seed"], r["status"]))
    lines += ["", "## Figures", "", "![makespan](fig_makespan.png)", "", "![distribution](fig_distribution.png)", "",
              "![replans](fig_replans.png)", ""]
    with open(os.path.join(out_dir, "report.md"), "w") as f:
        f.write("\n".join(lines))


def analyze(out_dir):
    rows = load(os.path.join(out_dir, "runs.csv"))
    okr = ok_rows(rows)
    g = group(okr)
    if not okr:
        sys.exit("analyze.py: no successful run in %s/runs.csv" % out_dir)
    instances = sorted({r["instance"] for r in okr})
    failures = sorted({r["failures"] for r in okr})
    pv = p_values(g, instances, failures)
    shares = repair_shares(g, instances, failures)
    report(out_dir, rows, okr, g, instances, failures, pv, shares)
    fig_makespan(g, instances, failures, os.path.join(out_dir, "fig_makespan.png"))
    fig_distribution(g, instances, failures, os.path.join(out_dir, "fig_distribution.png"))
    fig_replans(shares, instances, failures, os.path.join(out_dir, "fig_replans.png"))
    return pv, shares


def main():
    if len(sys.argv) == 2 and sys.argv[1] in ("-h", "--help"):
        print(__doc__.strip())
        return
    if len(sys.argv) != 2:
        sys.exit("usage: analyze.py DIR   (DIR/runs.csv)")
    out_dir = sys.argv[1]
    if not os.path.exists(os.path.join(out_dir, "runs.csv")):
        sys.exit("analyze.py: no %s" % os.path.join(out_dir, "runs.csv"))
    analyze(out_dir)
    print("analyze: wrote %s/report.md and 3 figures" % out_dir)


if __name__ == "__main__":
    main()
