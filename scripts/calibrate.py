#!/usr/bin/python3
"""The two calibrations of the research models, run and reported from their runs alone
(docs/research.md, "Calibrations"). Both run through glocal_sim on the calibration seeds (seed
base 2: none of them is a seed of the committed studies, which use base 1), one folder per
candidate value, each with its parameter overlay; an interrupted calibration resumes.

  scripts/calibrate.py first-replies DIR [--values 0.001,0.002,...] [--jobs 2]
      agent/seeded_check_s of the first_seeded reply model. Runs: GLocal, reply_policy
      first_seeded, re-plan 60 ticks, problems 1-3, failures 1-3, 10 runs per setting. Objective:
      the local-repair share of every (problem, failures) setting inside the paper's 67-88 %;
      the sum over the settings of each share's distance to that range, the smaller the better.
  scripts/calibrate.py adaptive-factor DIR [--values 0.9,1.0,...] [--jobs 2]
      agent/strategy_planner_factor of the adaptive approach's latency rule. Runs: planner-only and
      GLocal once, adaptive per value; problems 1-3, failures 1-3, full and partial failures,
      re-plan 5, 20 and 60 ticks (54 cells), 10 runs per setting. Objective: the cells where
      adaptive's median is no worse than the better of planner-only's and GLocal's (the goal), and
      the total shortfall where it is worse.
      A folder DIR/held_out_<value> (the same candidate run on the regime sweep's seeds and cells,
      scripts/benchmark.py ... --out DIR/held_out_<value>) is reported against the sweep's runs.
  scripts/calibrate.py report DIR      rebuild DIR/report.md from DIR/*/runs.csv
"""
import argparse
import csv
import os
import statistics
import subprocess
import sys
from collections import defaultdict

HERE = os.path.dirname(os.path.abspath(__file__))
SWEEP = os.path.join(HERE, "..", "results", "regime_sweep", "deterministic", "runs.csv")  # the held-out seeds' baseline
SEED_BASE = 2
RUNS = 10
PAPER_SHARE = (0.67, 0.88)
KINDS = {
    "first-replies": dict(key="seeded_check_s", values="0.001,0.002,0.003,0.004,0.005,0.0075,0.01",
                          overlay="agent: {reply_policy: first_seeded, seeded_check_s: %s}\n"),
    "adaptive-factor": dict(key="strategy_planner_factor", values="0.9,1.0,1.1,1.25,1.35,1.5,1.75,2.0",
                            overlay="agent: {strategy_planner_factor: %s}\n"),
}


def benchmark(out, jobs, approaches, costs, kinds, params=None):
    cmd = ["/usr/bin/python3", os.path.join(HERE, "benchmark.py"), "--backend", "sim", "--instances", "1,2,3",
           "--failures", "1,2,3", "--approaches", approaches, "--replan-ticks", costs, "--failure-kinds", kinds,
           "--runs", str(RUNS), "--seed", str(SEED_BASE), "--jobs", str(jobs), "--out", out, "--no-analysis"]
    if params:
        cmd += ["--params", params]
    subprocess.run(cmd, check=True)


def overlay(folder, text):
    os.makedirs(folder, exist_ok=True)
    path = os.path.join(folder, "params.yaml")
    with open(path, "w") as f:
        f.write("# Calibration candidate (scripts/calibrate.py).\n" + text)
    return path


def run(kind, out, values, jobs):
    spec = KINDS[kind]
    for v in values:
        folder = os.path.join(out, "%s_%s" % (spec["key"], v))
        params = overlay(folder, spec["overlay"] % v)
        if kind == "first-replies":
            benchmark(folder, jobs, "glocal", "60", "full", params)
        else:
            benchmark(folder, jobs, "adaptive", "5,20,60", "full,partial", params)
    if kind == "adaptive-factor":
        benchmark(os.path.join(out, "baselines"), jobs, "planner,glocal", "5,20,60", "full,partial")


def rows_of(path):
    with open(path) as f:
        return [r for r in csv.DictReader(f) if r["status"] == "ok"]


def candidates(out, key):
    """(value as text, folder) of every candidate folder, by value."""
    found = []
    for name in os.listdir(out):
        if name.startswith(key + "_") and os.path.exists(os.path.join(out, name, "runs.csv")):
            found.append((name[len(key) + 1:], os.path.join(out, name)))
    return sorted(found, key=lambda x: float(x[0]))


def share_distance(share):
    lo, hi = PAPER_SHARE
    return max(0.0, lo - share, share - hi)


def first_replies_report(out):
    lines = ["# Calibration of the first-replies model (agent/seeded_check_s)", "",
             "GLocal, reply_policy first_seeded, re-plan 60 ticks, problems 1–3, failures 1–3, %d runs per "
             "setting, seed base %d (the committed studies use base 1: these seeds are apart from theirs). "
             "Share: local repairs / all repairs of the setting's runs. Objective: the sum over the 9 settings "
             "of each share's distance to the paper's %d–%d %% (0: every setting inside)." % (
                 RUNS, SEED_BASE, PAPER_SHARE[0] * 100, PAPER_SHARE[1] * 100), "",
             "| seeded_check_s | shares, problems 1 / 2 / 3 (failures 1–3 each) | inside | objective |", "|---|---|---|---|"]
    scores = []
    for value, folder in candidates(out, "seeded_check_s"):
        repairs = defaultdict(lambda: [0, 0])
        for r in rows_of(os.path.join(folder, "runs.csv")):
            cell = repairs[(int(r["instance"]), int(r["failures"]))]
            cell[0] += int(r["replans_agents"])
            cell[1] += int(r["replans_agents"]) + int(r["replans_planner"])
        shares = {k: a / n for k, (a, n) in repairs.items() if n}
        objective = sum(share_distance(s) for s in shares.values())
        scores.append((objective, float(value), value))
        problems = sorted({i for i, _ in shares})
        text = " · ".join(" / ".join("%.0f" % (100 * shares[(i, f)]) for f in (1, 2, 3) if (i, f) in shares)
                          for i in problems)
        inside = sum(share_distance(s) == 0 for s in shares.values())
        lines.append("| %s | %s | %d of %d | %.3f |" % (value, text, inside, len(shares), objective))
    if scores:
        best = min(scores)
        lines += ["", "Smallest objective: seeded_check_s = %s (%.3f)." % (best[2], best[0])]
    return lines


def medians(rows):
    """(instance, failures, kind, cost, approach) -> median makespan."""
    g = defaultdict(list)
    for r in rows:
        g[(int(r["instance"]), int(r["failures"]), r["failure_kind"], int(r["replan_ticks"]), r["approach"])].append(
            int(r["makespan_ticks"]))
    return {k: statistics.median(v) for k, v in g.items()}


def adaptive_factor_report(out):
    base = os.path.join(out, "baselines", "runs.csv")
    if not os.path.exists(base):
        return ["# Calibration of the adaptive factor: no baselines/runs.csv yet"]
    m = medians(rows_of(base))
    cells = sorted({k[:4] for k in m})
    lines = ["# Calibration of the adaptive approach's factor (agent/strategy_planner_factor)", "",
             "Problems 1–3, failures 1–3, full and partial failures, re-plan 5, 20 and 60 ticks: %d cells, %d runs "
             "each, seed base %d (apart from the committed studies' base 1). Goal in a cell: adaptive's median "
             "makespan no worse than the better of planner-only's and GLocal's. Shortfall: how much worse, "
             "summed over the cells that miss [ticks]." % (len(cells), RUNS, SEED_BASE), "",
             "| strategy_planner_factor | cells meeting the goal | total shortfall [ticks] | largest miss [ticks] |",
             "|---|---|---|---|"]
    for value, folder in candidates(out, "strategy_planner_factor"):
        a = medians(rows_of(os.path.join(folder, "runs.csv")))
        met, short, worst, n = 0, 0.0, 0.0, 0
        for c in cells:
            if any(c + (x,) not in table for x, table in (("adaptive", a), ("planner", m), ("glocal", m))):
                continue  # a cell some side has no successful run in
            n += 1
            best = min(m[c + ("planner",)], m[c + ("glocal",)])
            miss = max(0.0, a[c + ("adaptive",)] - best)
            met += miss == 0
            short += miss
            worst = max(worst, miss)
        lines.append("| %s | %d of %d | %.1f | %.1f |" % (value, met, n, short, worst))
    return lines + held_out_lines(out)


def goal_cells(baseline, adaptive):
    """(cells meeting the goal, cells, total shortfall) of adaptive medians against a baseline's."""
    cells = sorted({k[:4] for k in baseline if k[4] == "planner"})
    met, short, n = 0, 0.0, 0
    for c in cells:
        if c + ("adaptive",) not in adaptive or c + ("glocal",) not in baseline or c + ("planner",) not in baseline:
            continue
        n += 1
        miss = max(0.0, adaptive[c + ("adaptive",)] - min(baseline[c + ("planner",)], baseline[c + ("glocal",)]))
        met += miss == 0
        short += miss
    return met, n, short


def held_out_lines(out):
    """Candidates run again on the regime sweep's own seeds (held out from the calibration), against
    the sweep's planner-only and GLocal runs; the sweep's adaptive runs are the default factor's."""
    sweep = SWEEP
    held = [(n[len("held_out_"):], os.path.join(out, n, "runs.csv")) for n in sorted(os.listdir(out))
            if n.startswith("held_out_") and os.path.exists(os.path.join(out, n, "runs.csv"))]
    if not held or not os.path.exists(sweep):
        return []
    base = medians(rows_of(sweep))
    lines = ["", "Held out: the regime sweep's seeds (base 1) and cells (costs 2–100 ticks), against its own "
             "planner-only and GLocal runs (`results/regime_sweep/deterministic/`):", "",
             "| strategy_planner_factor | cells meeting the goal | total shortfall [ticks] |", "|---|---|---|"]
    for value, path in [("1.25 (the sweep's own adaptive runs)", sweep)] + held:
        met, n, short = goal_cells(base, medians(rows_of(path)))
        lines.append("| %s | %d of %d | %.1f |" % (value, met, n, short))
    return lines


def report(out):
    lines = first_replies_report(out) if candidates(out, "seeded_check_s") else adaptive_factor_report(out)
    with open(os.path.join(out, "report.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("kind", choices=sorted(KINDS) + ["report"])
    ap.add_argument("dir")
    ap.add_argument("--values", default="", help="candidate values, comma-separated (default: the kind's list)")
    ap.add_argument("--jobs", type=int, default=2)
    a = ap.parse_args()
    if a.kind != "report":
        values = [v for v in (a.values or KINDS[a.kind]["values"]).split(",") if v]
        for v in values:
            try:
                if not float(v) > 0:
                    raise ValueError
            except ValueError:
                ap.error("--values: '%s' is not a number > 0" % v)
        run(a.kind, os.path.abspath(a.dir), values, a.jobs)
    elif not os.path.isdir(a.dir):
        ap.error("report: no folder %s" % a.dir)
    report(a.dir)
    return 0


if __name__ == "__main__":
    sys.exit(main())
