#!/usr/bin/python3
"""The size study's report and figure (docs/research.md, "Many missions per size"), from its
runs.csv files alone.

  scripts/size_study.py DIR    DIR/deterministic/runs.csv: planner-only at the swept re-plan
                               costs and GLocal at one (under reply_policy all GLocal never calls
                               the planner, so its makespan does not depend on the cost: every
                               GLocal row is checked for it, and the study stops if one did);
                               DIR/append/runs.csv, DIR/live/runs.csv (if present): GLocal under
                               the ablations agent/won_task_insertion append, agent/reply_state live
  ->  DIR/report.md, DIR/fig_break_even_by_size.png

What it computes, per mission size (tasks) and failure kind, missions as the unit of replication:
- the break-even re-plan cost of the pooled runs (every mission of the size, failures 1-3, every
  run): where median(planner-only) - median(GLocal) turns >= 0, linear between the swept costs;
  its 95 % interval from a two-stage bootstrap (missions resampled, then the runs of each);
- each mission's own break-even (the spread between missions of one size), and Spearman's rank
  correlation of the missions' break-evens with their size (does the break-even grow with size?);
- the paired comparison planner-only vs GLocal per size and failure count at two costs (Wilcoxon
  signed-rank over (mission, run) pairs, Holm across each table, Cliff's delta, the median paired
  difference with its bootstrap 95 % interval: scripts/paired_stats.py);
- the ablations: each variant's break-even and its median paired makespan against GLocal.
"""
import os
import random
import statistics
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from scipy.stats import spearmanr  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import paired_stats  # noqa: E402
from regime_analysis import break_even, cost_value, fmt_cost, load  # noqa: E402

BOOTSTRAP = 1000
SEED = 3  # the bootstrap's own stream: the report is the same each time it is rebuilt
ABLATIONS = (("append", "won task appended (agent/won_task_insertion append)"),
             ("live", "replies see the round's earlier wins (agent/reply_state live)"))
TABLE_COSTS = (5, 60)


class StudyError(Exception):
    pass


def glocal_table(rows, source):
    """(instance, kind) -> {(failures, run): makespan} of the GLocal rows; each must not have called
    the planner (else its makespan would depend on the cost, and one cost would not stand for all)."""
    g = defaultdict(dict)
    for r in rows:
        if r["approach"] != "glocal":
            continue
        if r["planner"] != 0:
            raise StudyError("%s: GLocal run (instance %d, failures %d, run %d, %s) called the planner %d times: "
                             "its makespan depends on the re-plan cost; sweep GLocal's costs too" % (
                                 source, r["instance"], r["failures"], r["run"], r["kind"], r["planner"]))
        g[(r["instance"], r["kind"])][(r["failures"], r["run"])] = r["makespan"]
    return g


def planner_table(rows):
    """(instance, kind, cost) -> {(failures, run): makespan}."""
    p = defaultdict(dict)
    for r in rows:
        if r["approach"] == "planner":
            p[(r["instance"], r["kind"], r["cost"])][(r["failures"], r["run"])] = r["makespan"]
    return p


def common_keys(p, g, instance, kind, costs):
    """The (failures, run) keys GLocal and planner-only have at every cost, for one mission."""
    keys = set(g.get((instance, kind), {}))
    for c in costs:
        keys &= set(p.get((instance, kind, c), {}))
    return sorted(keys)


def pooled_break_even(p, g, picks, kind, costs):
    """Break-even over `picks`, a list of (instance, [keys]) (an instance may appear twice)."""
    glocal = [g[(i, kind)][k] for i, keys in picks for k in keys]
    if not glocal:
        return None
    m = statistics.median(glocal)
    d = {c: statistics.median(p[(i, kind, c)][k] for i, keys in picks for k in keys) - m for c in costs}
    return break_even(costs, d)


def bootstrap_break_even(p, g, missions, kind, costs, rng):
    """Two-stage bootstrap: missions with replacement, then each chosen mission's runs."""
    values = []
    for _ in range(BOOTSTRAP):
        picks = []
        for _ in missions:
            i, keys = missions[rng.randrange(len(missions))]
            picks.append((i, [keys[rng.randrange(len(keys))] for _ in keys]))
        values.append(cost_value(pooled_break_even(p, g, picks, kind, costs)))
    values.sort()
    return values[int(0.025 * BOOTSTRAP)], values[int(0.975 * BOOTSTRAP) - 1]


def sizes_of(rows):
    """instance -> tasks (the executions of its runs: every task done once)."""
    tasks = defaultdict(list)
    for r in rows:
        tasks[r["instance"]].append(r["tasks"])
    return {i: int(statistics.median(t)) for i, t in tasks.items()}


def break_even_section(p, g, size, kinds, costs, rng, label):
    """Per (size, kind): pooled break-even, its interval, the missions' own break-evens."""
    out = {}
    for s in sorted(set(size.values())):
        for k in kinds:
            missions = [(i, common_keys(p, g, i, k, costs)) for i in sorted(size) if size[i] == s]
            missions = [(i, keys) for i, keys in missions if keys]
            if not missions:
                continue
            point = pooled_break_even(p, g, missions, k, costs)
            ci = bootstrap_break_even(p, g, missions, k, costs, rng)
            own = {i: cost_value(pooled_break_even(p, g, [(i, keys)], k, costs)) for i, keys in missions}
            out[(s, k)] = dict(point=point, ci=ci, own=own, runs=sum(len(keys) for _, keys in missions),
                               missions=len(missions), label=label)
    return out


def fmt_point(v, costs):
    return "> %d" % costs[-1] if v is None else v


def break_even_lines(be, kinds, costs):
    lines = ["| tasks | missions | kind | runs per cost | break-even [ticks] | 95 % interval | missions' own: min / median / max |",
             "|---|---|---|---|---|---|---|"]
    for (s, k), b in sorted(be.items(), key=lambda x: (x[0][0], kinds.index(x[0][1]))):
        own = sorted(b["own"].values())
        lines.append("| %d | %d | %s | %d | %s | [%s, %s] | %s / %s / %s |" % (
            s, b["missions"], k, b["runs"], fmt_point(b["point"], costs), fmt_cost(b["ci"][0], costs),
            fmt_cost(b["ci"][1], costs), fmt_cost(own[0], costs), fmt_cost(statistics.median(own), costs),
            fmt_cost(own[-1], costs)))
    return lines


def trend_lines(be, size, kinds, costs):
    """Spearman's rho of the missions' own break-evens against their size, per kind (a break-even
    beyond the sweep ranks above every swept value: rank statistics need no number for it)."""
    lines = []
    for k in kinds:
        pairs = [(size[i], v) for (s, kk), b in be.items() if kk == k for i, v in b["own"].items()]
        if len(pairs) < 3:
            continue
        rho, pv = spearmanr([x for x, _ in pairs], [min(v, costs[-1] + 1) for _, v in pairs])
        lines.append("- %s failures: Spearman's ρ = %+.2f over %d missions (p = %.3g)" % (k, rho, len(pairs), pv))
    return lines


def mission_groups(a, b, size, s, keep=lambda key: True):
    """Per mission of size s, the paired differences a - b over the keys both have (in key order),
    and the pooled a and b values."""
    groups, x, y = [], [], []
    for i in sorted(size):
        if size[i] != s:
            continue
        ai, bi = a(i), b(i)
        keys = [k for k in sorted(set(ai) & set(bi)) if keep(k)]
        if keys:
            groups.append([ai[k] - bi[k] for k in keys])
            x += [ai[k] for k in keys]
            y += [bi[k] for k in keys]
    return groups, x, y


def two_stage_ci(groups, rng):
    """95 % interval of the pooled median difference: missions resampled, then each one's runs."""
    values = []
    for _ in range(BOOTSTRAP):
        pooled = []
        for _ in groups:
            g = groups[rng.randrange(len(groups))]
            pooled += [g[rng.randrange(len(g))] for _ in g]
        values.append(statistics.median(pooled))
    values.sort()
    return values[int(0.025 * BOOTSTRAP)], values[int(0.975 * BOOTSTRAP) - 1]


def compare_by_mission(groups, x, y, rng):
    """Missions are the unit: Wilcoxon signed-rank over the missions' mean paired differences;
    Cliff's delta and the median over the pooled pairs, the latter with its two-stage interval."""
    means = [statistics.mean(g) for g in groups]
    return dict(missions=len(groups), n=len(x), p=paired_stats.signed_rank_p(means, [0.0] * len(means)),
                delta=paired_stats.cliffs_delta(x, y), median=statistics.median([a - b for a, b in zip(x, y)]),
                ci=two_stage_ci(groups, rng))


def paired_table(p, g, size, kind, cost, failures, rng):
    """(size, failures) -> compare_by_mission(planner at `cost` - GLocal); `holm` across the table."""
    out = {}
    for s in sorted(set(size.values())):
        for f in failures:
            groups, x, y = mission_groups(lambda i: p.get((i, kind, cost), {}), lambda i: g.get((i, kind), {}), size, s,
                                          lambda key: key[0] == f)
            if groups:
                out[(s, f)] = compare_by_mission(groups, x, y, rng)
    keys = sorted(out)
    for key, adjusted in zip(keys, paired_stats.holm([out[key]["p"] for key in keys])):
        out[key]["holm"] = adjusted
    return out


def fmt_p(v):
    return "–" if v is None else ("%.2g" % v if v >= 0.001 else "< 0.001")


def paired_lines(table, cost, kind):
    lines = ["", "#### Re-plan cost %d ticks, %s failures (planner-only − GLocal)" % (cost, kind), "",
             "| tasks | failures | missions | pairs | p (signed-rank, missions) | Holm | δ | Δ [ticks] | 95 % interval |",
             "|---|---|---|---|---|---|---|---|---|"]
    wins = {"planner": 0, "glocal": 0}
    for (s, f), c in sorted(table.items()):
        lo, hi = c["ci"]
        if c["holm"] is not None and c["holm"] < 0.05:
            side = c["median"] if c["median"] != 0 else c["delta"]
            if side:
                wins["glocal" if side > 0 else "planner"] += 1
        lines.append("| %d | %d | %d | %d | %s | %s | %+.2f | %+.0f | [%+.0f, %+.0f] |" % (
            s, f, c["missions"], c["n"], fmt_p(c["p"]), fmt_p(c["holm"]), c["delta"], c["median"], lo, hi))
    lines += ["", "Significant after Holm: GLocal ahead in %d of %d settings, planner-only in %d." % (
        wins["glocal"], len(table), wins["planner"])]
    return lines


def ablation_lines(g, variants, size, kinds, rng):
    """Per variant, size and kind: variant − GLocal, paired, missions as the unit."""
    lines = ["| variant | tasks | kind | missions | pairs | p (signed-rank, missions) | δ | Δ median [ticks] | 95 % interval |",
             "|---|---|---|---|---|---|---|---|---|"]
    for name, v in variants.items():
        for s in sorted(set(size.values())):
            for k in kinds:
                groups, x, y = mission_groups(lambda i: v.get((i, k), {}), lambda i: g.get((i, k), {}), size, s)
                if not groups:
                    continue
                c = compare_by_mission(groups, x, y, rng)
                lo, hi = c["ci"]
                lines.append("| %s | %d | %s | %d | %d | %s | %+.2f | %+.0f | [%+.0f, %+.0f] |" % (
                    name, s, k, c["missions"], c["n"], fmt_p(c["p"]), c["delta"], c["median"], lo, hi))
    return lines


def fig_break_even(be_by_label, kinds, costs, path):
    fig, axes = plt.subplots(1, len(kinds), figsize=(5.2 * len(kinds), 3.8), sharey=True, squeeze=False)
    styles = {"GLocal": "tab:blue", "append": "tab:orange", "live": "tab:green"}
    cap = costs[-1] * 1.15
    for ax, k in zip(axes[0], kinds):
        for label, be in be_by_label.items():
            cells = sorted((s, b) for (s, kk), b in be.items() if kk == k)
            if not cells:
                continue
            xs = [s for s, _ in cells]
            color = styles.get(label, "tab:gray")
            ax.plot(xs, [min(cost_value(b["point"]), cap) for _, b in cells], marker="o", color=color, label=label)
            ax.fill_between(xs, [min(b["ci"][0], cap) for _, b in cells], [min(b["ci"][1], cap) for _, b in cells],
                            color=color, alpha=0.15)
            if label == "GLocal":
                for s, b in cells:
                    own = list(b["own"].values())
                    jitter = [s * (1 + 0.04 * (j - len(own) / 2) / len(own)) for j in range(len(own))]
                    ax.scatter(jitter, [min(v, cap) for v in own], s=8, color=color, alpha=0.5)
        ax.set_xscale("log")
        ax.set_xlabel("mission size [tasks]")
        ax.set_title("%s failures" % k, fontsize=10)
        ax.axhline(costs[-1], color="gray", lw=0.6, ls=":")
        ax.grid(alpha=0.3)
    axes[0][0].set_ylabel("break-even re-plan cost [ticks]")
    axes[0][0].legend(fontsize=8)
    fig.suptitle("Break-even by size: pooled (line), 95 %% two-stage bootstrap (band), each mission (dots); "
                 "above the dotted line: > %d" % costs[-1], fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def report(study):
    rows, bad = load(os.path.join(study, "deterministic", "runs.csv"))
    g = glocal_table(rows, "deterministic/runs.csv")
    p = planner_table(rows)
    costs = sorted({r["cost"] for r in rows if r["approach"] == "planner"})
    kinds = [k for k in ("full", "partial") if any(r["kind"] == k for r in rows)]
    failures = sorted({r["failures"] for r in rows})
    size = sizes_of(rows)
    rng = random.Random(SEED)
    be = break_even_section(p, g, size, kinds, costs, rng, "GLocal")
    variants, be_by_label, counts = {}, {"GLocal": be}, ["deterministic/ %d ok, %d excluded" % (len(rows), bad)]
    for name, _ in ABLATIONS:
        path = os.path.join(study, name, "runs.csv")
        if os.path.exists(path):
            vrows, vbad = load(path)
            variants[name] = glocal_table(vrows, name + "/runs.csv")
            be_by_label[name] = break_even_section(p, variants[name], size, kinds, costs, rng, name)
            counts.append("%s/ %d ok, %d excluded" % (name, len(vrows), vbad))
    missions = defaultdict(int)
    for s in size.values():
        missions[s] += 1
    lines = ["# The size study: many missions per size", "",
             "Generated by `scripts/size_study.py %s` from the runs.csv files alone." % os.path.basename(study.rstrip("/")),
             "Runs: %s (excluded: partial failures that never came before the mission ended)." % "; ".join(counts),
             "Missions: %s." % ", ".join("%d of %d tasks" % (missions[s], s) for s in sorted(missions)),
             "Re-plan costs swept for planner-only: %s ticks." % ", ".join(str(c) for c in costs), "",
             "## Break-even re-plan cost by size", "",
             "Pooled over the missions of a size, failures %s and every run; the interval resamples the "
             "missions, then the runs of each (%d resamples, seed %d); a mission's own break-even pools its "
             "own runs." % (", ".join(str(f) for f in failures), BOOTSTRAP, SEED), ""]
    lines += break_even_lines(be, kinds, costs)
    lines += ["", "Does the break-even grow with the mission's size (missions as the unit)?", ""]
    lines += trend_lines(be, size, kinds, costs)
    lines += ["", "## Planner-only vs GLocal, paired over (mission, run)", "",
              "Missions are the unit: p is Wilcoxon's signed-rank test over the missions' mean paired "
              "differences (runs of one mission share its layout, so they are not independent); Holm: across "
              "each table; δ: Cliff's delta of planner-only against GLocal over the pooled pairs (> 0: the "
              "planner's makespans are larger); Δ: the pooled median paired difference with its two-stage "
              "bootstrap 95 % interval (missions, then runs)."]
    for cost in TABLE_COSTS:
        if cost not in costs:
            continue
        for k in kinds:
            lines += paired_lines(paired_table(p, g, size, k, cost, failures, rng), cost, k)
    if variants:
        lines += ["", "## Ablations: what each rule carries", "",
                  "Each variant is GLocal with one rule changed, on the same missions and seeds: %s." % "; ".join(
                      "**%s**: %s" % (n, d) for n, d in ABLATIONS if n in variants), "",
                  "Break-even of each variant against planner-only (a higher break-even: local repair pays "
                  "only against costlier re-plans, so the rule changed carried that much of GLocal's advantage):", ""]
        for name in variants:
            lines += ["", "**%s**" % name, ""] + break_even_lines(be_by_label[name], kinds, costs)
        lines += ["", "Makespan of each variant against GLocal (paired; Δ > 0: the variant is slower):", ""]
        lines += ablation_lines(g, variants, size, kinds, rng)
    fig_break_even(be_by_label, kinds, costs, os.path.join(study, "fig_break_even_by_size.png"))
    with open(os.path.join(study, "report.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    return lines


def main():
    if len(sys.argv) != 2 or sys.argv[1] in ("-h", "--help"):
        print(__doc__.strip())
        return 0 if sys.argv[1:] in (["-h"], ["--help"]) else 2
    study = sys.argv[1]
    if not os.path.exists(os.path.join(study, "deterministic", "runs.csv")):
        sys.stderr.write("size_study: no %s\n" % os.path.join(study, "deterministic", "runs.csv"))
        return 2
    try:
        report(study)
    except StudyError as e:
        sys.stderr.write("size_study: %s\n" % e)
        return 1
    print("size_study: wrote %s and %s" % (os.path.join(study, "report.md"), os.path.join(study, "fig_break_even_by_size.png")))
    return 0


if __name__ == "__main__":
    sys.exit(main())
