#!/usr/bin/python3
"""The regime study's report and figures, from the sweeps' runs.csv files alone.

  scripts/regime_analysis.py DIR      DIR/deterministic/runs.csv (re-plan cost swept in ticks) and,
                                      if present, DIR/realtime_*/runs.csv (the real-time model,
                                      one folder per clock rate); or DIR/runs.csv of one sweep
  ->  DIR/report.md, DIR/fig_break_even.png, DIR/fig_break_even_size.png, DIR/fig_adaptive.png

What it computes (docs/research.md:
- per (problem, failure kind, re-plan cost): the median makespan of every approach over failures
  1-3 pooled, and median(planner-only) - median(approach) with a 95 % bootstrap interval (runs
  resampled jointly: every approach of one run index met the same seed);
- the break-even re-plan cost per problem and failure kind: where median(planner) -
  median(glocal) turns from negative to >= 0 (linear between the swept costs), with a 95 %
  bootstrap interval (the runs resampled jointly across the costs, the break-even recomputed
  from each resample), and as a function of mission size (DIR/fig_break_even_size.png);
- the adaptive approach's goal: in how many (problem, failures, kind, cost) cells its median is
  no worse than the better of planner-only and GLocal, with Wilcoxon rank-sum p-values against
  each, and against the oracle (per run the better of the two: a bound, not a strategy); the same
  for each DIR/lookahead*/runs.csv (adaptive under that folder's params.yaml, e.g. the lookahead
  strategy) against the planner-only and GLocal runs of DIR/deterministic/;
- for the real-time folders: medians per approach and cell, and the re-plan cost it amounted to.
"""
import csv
import math
import os
import random
import statistics
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from adaptive_cells import goal_cells  # noqa: E402

APPROACHES = ("planner", "glocal", "agents", "adaptive")
COLORS = {"planner": "tab:red", "glocal": "tab:blue", "agents": "tab:green", "adaptive": "tab:purple"}
BOOTSTRAP = 2000


def load(path):
    """Rows of one runs.csv with status ok, typed; and how many were not ok."""
    rows, bad = [], 0
    with open(path) as f:
        for r in csv.DictReader(f):
            if r["status"] != "ok":
                bad += 1
                continue
            rows.append(dict(instance=int(r["instance"]), failures=int(r["failures"]), approach=r["approach"],
                             run=int(r["run"]), makespan=int(r["makespan_ticks"]), planner=int(r["replans_planner"]),
                             agents=int(r["replans_agents"]), cost=int(r.get("replan_ticks") or 0),
                             kind=r.get("failure_kind") or "full", wall=float(r["wall_time_s"] or 0),
                             tasks=int(r["executions"])))
    return rows, bad


def index(rows):
    """(instance, kind, cost, approach) -> {(failures, run): makespan}."""
    g = defaultdict(dict)
    for r in rows:
        g[(r["instance"], r["kind"], r["cost"], r["approach"])][(r["failures"], r["run"])] = r["makespan"]
    return g


def median_diff_ci(a, b, rng):
    """median(a) - median(b) over the keys both have, with a 95 % bootstrap interval (paired keys)."""
    keys = sorted(set(a) & set(b))
    if not keys:
        return None
    d = statistics.median(a[k] for k in keys) - statistics.median(b[k] for k in keys)
    boot = []
    for _ in range(BOOTSTRAP):
        sample = [keys[rng.randrange(len(keys))] for _ in keys]
        boot.append(statistics.median(a[k] for k in sample) - statistics.median(b[k] for k in sample))
    boot.sort()
    return d, boot[int(0.025 * BOOTSTRAP)], boot[int(0.975 * BOOTSTRAP) - 1], len(keys)


def break_even(costs, diffs):
    """The re-plan cost where the difference (planner - glocal) first reaches >= 0, linear between
    swept costs; None if it never does, the first cost if it already does there."""
    prev = None
    for c in costs:
        d = diffs.get(c)
        if d is None:
            continue
        if d >= 0:
            if prev is None:
                return "<= %d" % c
            c0, d0 = prev
            return "%.1f" % (c0 + (c - c0) * (-d0) / (d - d0))
        prev = (c, d)
    return None


def cost_value(text):
    """A break_even result as a number: "<= c" (no worse already at the first swept cost) is c,
    None (never within the sweep) is inf."""
    if text is None:
        return math.inf
    return float(text[3:]) if text.startswith("<= ") else float(text)


def break_even_ci(g, i, k, costs, rng):
    """The break-even cost's 95 % bootstrap interval: the runs (failures, run index: the same seeds
    at every cost) resampled jointly, the medians and the break-even recomputed from each resample."""
    p = {c: g.get((i, k, c, "planner"), {}) for c in costs}
    q = {c: g.get((i, k, c, "glocal"), {}) for c in costs}
    keys = sorted(set.intersection(*[set(p[c]) & set(q[c]) for c in costs]))
    if not keys:
        return None
    values = []
    for _ in range(BOOTSTRAP):
        sample = [keys[rng.randrange(len(keys))] for _ in keys]
        d = {c: statistics.median(p[c][x] for x in sample) - statistics.median(q[c][x] for x in sample) for c in costs}
        values.append(cost_value(break_even(costs, d)))
    values.sort()
    return values[int(0.025 * BOOTSTRAP)], values[int(0.975 * BOOTSTRAP) - 1]


def fmt_cost(v, costs):
    return "> %d" % costs[-1] if v == math.inf else "%.1f" % v


def break_even_size_section(rows, g, instances, kinds, costs, breaks, out_dir, lines):
    """The break-even costs with their intervals, per mission size (tasks), and the figure."""
    rng = random.Random(2)  # its own stream: the intervals above stay as they were
    tasks = {i: int(statistics.median(r["tasks"] for r in rows if r["instance"] == i)) for i in instances}
    lines += ["", "### Break-even re-plan cost with its 95 % bootstrap interval [ticks], by mission size", "",
              "One mission per size: size and instance are the same thing here (docs/research.md).", "",
              "| problem | tasks | " + " | ".join(kinds) + " |", "|---|---|" + "---|" * len(kinds)]
    cis = {}
    for i in instances:
        row = []
        for k in kinds:
            cis[(i, k)] = break_even_ci(g, i, k, costs, rng)
            point = breaks[(i, k)]
            row.append("–" if cis[(i, k)] is None else "%s [%s, %s]" % (
                point or "> %d" % costs[-1], fmt_cost(cis[(i, k)][0], costs), fmt_cost(cis[(i, k)][1], costs)))
        lines.append("| %d | %d | %s |" % (i, tasks[i], " | ".join(row)))
    fig_break_even_size(breaks, cis, tasks, instances, kinds, costs, os.path.join(out_dir, "fig_break_even_size.png"))
    return cis


def fig_break_even_size(breaks, cis, tasks, instances, kinds, costs, path):
    fig, ax = plt.subplots(figsize=(5.5, 3.8))
    for k, color in zip(kinds, ("tab:blue", "tab:orange", "tab:green")):
        shown = [i for i in instances if cis.get((i, k))]
        if not shown:
            continue
        xs = [tasks[i] for i in shown]
        ax.plot(xs, [min(cost_value(breaks[(i, k)]), costs[-1]) for i in shown], marker="o", color=color,
                label="%s failures" % k)
        ax.fill_between(xs, [min(cis[(i, k)][0], costs[-1]) for i in shown],
                        [min(cis[(i, k)][1], costs[-1]) for i in shown], color=color, alpha=0.2)
    ax.set_xlabel("mission size [tasks] (one mission each)")
    ax.set_ylabel("break-even re-plan cost [ticks]")
    ax.set_xticks([tasks[i] for i in instances])
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title("Break-even re-plan cost, 95 %% bootstrap bands (capped at %d)" % costs[-1], fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def deterministic_section(rows, bad, out_dir, lines, variants=()):
    g = index(rows)
    rng = random.Random(1)
    instances = sorted({r["instance"] for r in rows})
    kinds = [k for k in ("full", "partial", "mixed") if any(r["kind"] == k for r in rows)]
    costs = sorted({r["cost"] for r in rows})
    fails = sorted({r["failures"] for r in rows})
    runs = sorted({r["run"] for r in rows})
    lines += ["## Deterministic re-plan model: re-plan cost swept", "",
              "%d runs ok, %d not ok (excluded; their status is in runs.csv); problems %s, failures %s, failure kinds %s, "
              "re-plan costs %s ticks, %d runs per cell." % (len(rows), bad, instances, fails, kinds, costs, len(runs)),
              ""]
    # Medians and differences, failures pooled.
    diffs = {}
    lines += ["### Median makespan [ticks], failures %s pooled; planner − approach with 95 %% bootstrap interval" % fails,
              "", "| problem | kind | cost | planner | glocal | agents | adaptive | planner − glocal | planner − agents | planner − adaptive |",
              "|---|---|---|---|---|---|---|---|---|---|"]
    for i in instances:
        for k in kinds:
            for c in costs:
                med = {}
                for a in APPROACHES:
                    v = g.get((i, k, c, a), {})
                    med[a] = "%.0f" % statistics.median(v.values()) if v else "–"
                cells = []
                for a in ("glocal", "agents", "adaptive"):
                    res = median_diff_ci(g.get((i, k, c, "planner"), {}), g.get((i, k, c, a), {}), rng)
                    diffs[(i, k, c, a)] = res
                    cells.append("–" if res is None else "%+.0f [%+.0f, %+.0f]" % res[:3])
                lines.append("| %d | %s | %d | %s | %s | %s | %s | %s |" % (
                    i, k, c, med["planner"], med["glocal"], med["agents"], med["adaptive"], " | ".join(cells)))
    # Break-even costs.
    lines += ["", "### Break-even re-plan cost [ticks]: where GLocal's median stops being worse than planner-only's",
              "", "| problem | " + " | ".join(kinds) + " |", "|---|" + "---|" * len(kinds)]
    breaks = {}
    for i in instances:
        row = []
        for k in kinds:
            d = {c: diffs[(i, k, c, "glocal")][0] for c in costs if diffs.get((i, k, c, "glocal"))}
            breaks[(i, k)] = break_even(costs, d)
            row.append(breaks[(i, k)] or "> %d (never within the sweep)" % costs[-1])
        lines.append("| %d | %s |" % (i, " | ".join(row)))
    break_even_size_section(rows, g, instances, kinds, costs, breaks, out_dir, lines)
    # The adaptive approach's goal, per (problem, failures, kind, cost) cell.
    lines += ["", "### Adaptive vs the better of planner-only and GLocal, per cell", ""]
    achieved, total = goal_cells(g, g, instances, fails, kinds, costs, "adaptive", lines)
    for name, variant_rows, variant_bad in variants:
        params = os.path.join(out_dir, name, "params.yaml")
        lines += ["", "### Adaptive with the parameters of `%s/params.yaml` vs the better of planner-only and GLocal, "
                  "per cell" % name, "", "%d runs (%d not ok, left out); planner-only and GLocal from `deterministic/`."
                  % (len(variant_rows) + variant_bad, variant_bad), ""]
        if os.path.exists(params):
            lines += ["```yaml"] + [l for l in open(params).read().splitlines() if not l.startswith("#")] + ["```", ""]
        goal_cells(g, index(variant_rows), instances, fails, kinds, costs, name, lines)
    lines.append("")
    fig_break_even(diffs, instances, kinds, costs, os.path.join(out_dir, "fig_break_even.png"))
    fig_adaptive(g, instances, kinds, costs, os.path.join(out_dir, "fig_adaptive.png"))
    return breaks, (achieved, total)



def style(ax, i, k, costs, ylabel, legend):
    """The axes every panel of both figures shares: re-plan cost on a log scale."""
    ax.set_xscale("log")
    ax.set_xticks(costs)
    ax.set_xticklabels([str(c) for c in costs], fontsize=8)
    ax.set_title("problem %d, %s failures" % (i, k), fontsize=10)
    ax.set_xlabel("re-plan cost [ticks]")
    ax.set_ylabel(ylabel, fontsize=8)
    ax.grid(alpha=0.3)
    if legend:
        ax.legend(fontsize=8)


def fig_break_even(diffs, instances, kinds, costs, path):
    fig, axes = plt.subplots(len(kinds), len(instances), figsize=(4.3 * len(instances), 3.3 * len(kinds)),
                             squeeze=False, sharex=True)
    for r, k in enumerate(kinds):
        for col, i in enumerate(instances):
            ax = axes[r][col]
            lows, highs, agents = [], [], []
            for a in ("glocal", "agents", "adaptive"):
                pts = [(c, diffs[(i, k, c, a)]) for c in costs if diffs.get((i, k, c, a))]
                if not pts:
                    continue
                xs = [c for c, _ in pts]
                ys = [d[0] for _, d in pts]
                ax.plot(xs, ys, marker="o", color=COLORS[a], label=a)
                ax.fill_between(xs, [d[1] for _, d in pts], [d[2] for _, d in pts], color=COLORS[a], alpha=0.15)
                if a == "agents":
                    agents = ys
                else:
                    lows += [d[1] for _, d in pts]
                    highs += [d[2] for _, d in pts]
            ax.axhline(0, color="black", linewidth=0.8)
            if lows:
                # Scaled to the hybrid approaches; agents-only, far below on large missions, is
                # named where it leaves the plot.
                lo, hi = min(lows + [0]), max(highs + [0])
                pad = 0.1 * (hi - lo)
                ax.set_ylim(lo - pad, hi + pad)
                if agents and min(agents) < lo - pad:
                    ax.text(0.02, 0.03, "agents: %+.0f to %+.0f (below)" % (min(agents), max(agents)),
                            transform=ax.transAxes, color=COLORS["agents"], fontsize=8)
            style(ax, i, k, costs, "median planner − approach [ticks]", r == 0 and col == 0)
    fig.suptitle("Above 0 the approach beats planner-only (95 % bootstrap bands); failures 1–3 pooled")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def fig_adaptive(g, instances, kinds, costs, path):
    fig, axes = plt.subplots(len(kinds), len(instances), figsize=(4.3 * len(instances), 3.3 * len(kinds)),
                             squeeze=False, sharex=True)
    for r, k in enumerate(kinds):
        for col, i in enumerate(instances):
            ax = axes[r][col]
            for a in APPROACHES:
                pts = [(c, statistics.median(g[(i, k, c, a)].values())) for c in costs if g.get((i, k, c, a))]
                if pts:
                    ax.plot([c for c, _ in pts], [m for _, m in pts], marker="o", color=COLORS[a], label=a)
            style(ax, i, k, costs, "median makespan [ticks]", r == 0 and col == 0)
    fig.suptitle("Median makespan vs re-plan cost, failures 1–3 pooled")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def realtime_section(name, rows, bad, lines):
    g = defaultdict(list)
    planner_replans = defaultdict(int)
    for r in rows:
        g[(r["instance"], r["failures"], r["kind"], r["approach"])].append(r["makespan"])
        planner_replans[r["approach"]] += r["planner"]
    instances = sorted({r["instance"] for r in rows})
    fails = sorted({r["failures"] for r in rows})
    kinds = [k for k in ("full", "partial", "mixed") if any(r["kind"] == k for r in rows)]
    lines += ["## Real-time re-plan model: %s" % name, "",
              "%d runs ok, %d not ok. The plan takes effect when it arrives; the GA's wall time at the clock's rate "
              "is the re-plan cost." % (len(rows), bad), "",
              "| problem | failures | kind | planner | glocal | agents | adaptive | best |", "|---|---|---|---|---|---|---|---|"]
    wins = defaultdict(int)
    for i in instances:
        for f in fails:
            for k in kinds:
                med = {a: statistics.median(g[(i, f, k, a)]) for a in APPROACHES if g.get((i, f, k, a))}
                if not med:
                    continue
                best = min(med, key=lambda a: (med[a], APPROACHES.index(a)))
                wins[best] += 1
                lines.append("| %d | %d | %s | %s | %s |" % (i, f, k, " | ".join(
                    "%.0f" % med[a] if a in med else "–" for a in APPROACHES), best))
    lines += ["", "Lowest median per cell: " + ", ".join("%s %d" % (a, wins[a]) for a in APPROACHES) + ".", ""]


def main():
    if len(sys.argv) != 2 or sys.argv[1] in ("-h", "--help"):
        print(__doc__)
        sys.exit(0 if len(sys.argv) == 2 else 2)
    out_dir = sys.argv[1]
    det = os.path.join(out_dir, "deterministic", "runs.csv")
    if not os.path.exists(det):
        det = os.path.join(out_dir, "runs.csv")
    if not os.path.exists(det):
        sys.exit("regime_analysis: no %s/deterministic/runs.csv or %s/runs.csv" % (out_dir, out_dir))
    lines = ["# Regime study", ""]
    rows, bad = load(det)
    # Adaptive under other strategy parameters (lookahead*/: the same grid, approach adaptive only).
    variants = [(sub,) + load(os.path.join(out_dir, sub, "runs.csv")) for sub in sorted(os.listdir(out_dir))
                if sub.startswith("lookahead") and os.path.exists(os.path.join(out_dir, sub, "runs.csv"))]
    breaks, (achieved, total) = deterministic_section(rows, bad, out_dir, lines, variants)
    for sub in sorted(os.listdir(out_dir)):
        path = os.path.join(out_dir, sub, "runs.csv")
        if sub.startswith("realtime") and os.path.exists(path):
            rt_rows, rt_bad = load(path)
            realtime_section(sub, rt_rows, rt_bad, lines)
    with open(os.path.join(out_dir, "report.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("regime_analysis: %s/report.md; break-even %s; adaptive achieves %d of %d cells" % (
        out_dir, ", ".join("P%d %s: %s" % (i, k, v) for (i, k), v in sorted(breaks.items())), achieved, total))


if __name__ == "__main__":
    main()
