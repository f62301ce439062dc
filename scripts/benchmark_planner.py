#!/usr/bin/python3
"""Planner benchmark (not a test): wall time and makespan of glocal_plan at the paper's settings.

Prints one row per plan for problems 1-3 (several seeds: median wall time) and for every
min-max mTSP instance in benchmarks/mtsp (gap to the best-known value).

With --reference PLAN (a glocal_plan built from another commit), every plan of the benchmark
problems is also run with that binary, interleaved seed by seed so both see the same machine
load, and the table adds its median wall time, the median of the per-seed time ratios, and
whether both binaries gave the same makespan on every seed (bit-identical search).

usage: scripts/benchmark_planner.py [--seeds N] [--mtsp-dir DIR] [--mode paper] [--time-limit S]
                                    [--reference PLAN] [--no-mtsp] [--no-problems]
                                    [--mtsp-seeds K] [--missions FILE ...]

--mtsp-seeds K plans every mTSP instance with seeds 1..K (default 1) and prints each row's mean,
best and worst gap, and per seed the mean gap over all rows and over the rows whose best-known
lies above the lower bound (a time-limited search varies with the machine's load: report the
spread, not one run).

--missions benchmarks other mission files in place of problems 1-3 (e.g. the 300- and 1000-task
missions of benchmarks/missions/).
"""
import argparse
import os
import re
import statistics
import subprocess
import sys
import tempfile

import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PLAN = os.environ.get("GLOCAL_PLAN", os.path.join(ROOT, "devel", "lib", "glocal_planner", "glocal_plan"))
SUMMARY = re.compile(r"makespan ([0-9.]+) s.* (\d+) (?:generations|iterations).* wall ([0-9.]+) s")


def plan(mission, *extra, binary=PLAN):
    r = subprocess.run([binary, mission, *extra], capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit("glocal_plan failed on %s: %s" % (mission, r.stderr.strip()))
    m = SUMMARY.search(r.stdout)
    if not m:
        sys.exit("unexpected glocal_plan output: " + r.stdout)
    return float(m.group(1)), int(m.group(2)), float(m.group(3))


def plan_body(path):
    """A plan file without its planner line (which holds the wall time): equal bodies mean the
    same makespan to the last digit and the same assignments."""
    with open(path) as f:
        return [line for line in f if not line.startswith("planner:")]


def tasks_of(mission):
    """The number of tasks of a mission file (its tasks: list)."""
    with open(mission) as f:
        return len(yaml.safe_load(f).get("tasks") or [])


def best_knowns(mtsp_dir):
    """(instance, m, best-known, LB) rows from the README table of the mtsp folder."""
    rows = []
    with open(os.path.join(mtsp_dir, "README.md")) as f:
        for line in f:
            cells = [c.strip() for c in line.strip().strip("|").split("|")]
            if len(cells) == 5 and cells[2].isdigit():
                rows.append((cells[0], int(cells[2]), float(cells[3]), float(cells[4])))
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--seeds", type=int, default=5, help="seeds per benchmark problem (default 5)")
    ap.add_argument("--mtsp-dir", default=os.path.join(ROOT, "benchmarks", "mtsp"))
    ap.add_argument("--mode", default="paper")
    ap.add_argument("--time-limit", type=float, default=0.0, help="seconds per plan, 0 = paper's 5000 generations")
    ap.add_argument("--reference", help="a second glocal_plan binary to compare with, run interleaved")
    ap.add_argument("--no-mtsp", action="store_true", help="skip the mtsp instances")
    ap.add_argument("--no-problems", action="store_true", help="skip the benchmark problems (mtsp only)")
    ap.add_argument("--mtsp-seeds", type=int, default=1, help="seeds 1..K per mtsp instance (default 1)")
    ap.add_argument("--missions", nargs="+", metavar="FILE", help="mission files in place of problems 1-3")
    a = ap.parse_args()
    missions = a.missions or [os.path.join(ROOT, "config", "missions", "problem_%d.yaml" % i) for i in (1, 2, 3)]
    if a.mtsp_seeds < 1:
        sys.exit("--mtsp-seeds %d: must be at least 1" % a.mtsp_seeds)
    for mission in missions:
        if not os.path.isfile(mission):
            sys.exit("--missions %s: no such file" % mission)
    if a.reference and not os.access(a.reference, os.X_OK):
        sys.exit("--reference %s: not an executable" % a.reference)
    extra = ["--mode", a.mode] + (["--time-limit", str(a.time_limit)] if a.time_limit > 0 else [])

    if not a.no_problems:
        benchmark_problems(a, missions, extra)
    if not a.no_mtsp:
        benchmark_mtsp(a, extra)


def benchmark_problems(a, missions, extra):
    """One row per mission: median wall time and makespan over seeds 1..--seeds."""
    print("## Benchmark problems (population and generations of planner.yaml, mode %s)" % a.mode)
    rate = "iterations/s" if a.mode == "enhanced" else "generations/s"
    header = "| problem | tasks | seeds | median wall [s] | %s | median makespan [s] | best makespan [s] |" % rate
    rule = "|---|---|---|---|---|---|---|"
    if a.reference:
        header += " reference wall [s] | time ratio | same plans |"
        rule += "---|---|---|"
    print(header)
    print(rule)
    for mission in missions:
        runs, refs, same = [], [], True
        for s in range(1, a.seeds + 1):
            if not a.reference:
                runs.append(plan(mission, "--seed", str(s), *extra))
                continue
            with tempfile.TemporaryDirectory() as tmp:
                mine, theirs = os.path.join(tmp, "plan.yaml"), os.path.join(tmp, "reference.yaml")
                runs.append(plan(mission, "--seed", str(s), "-o", mine, *extra))
                refs.append(plan(mission, "--seed", str(s), "-o", theirs, *extra, binary=a.reference))
                same = same and plan_body(mine) == plan_body(theirs)
        walls = [w for _, _, w in runs]
        spans = [ms for ms, _, _ in runs]
        speed = statistics.median([g / w for _, g, w in runs if w > 0])
        row = "| %s | %d | %d | %.3f | %.0f | %.1f | %.1f |" % (
            os.path.splitext(os.path.basename(mission))[0], tasks_of(mission), a.seeds, statistics.median(walls), speed,
            statistics.median(spans), min(spans))
        if a.reference:
            ratio = statistics.median([w / rw for (_, _, w), (_, _, rw) in zip(runs, refs) if rw > 0])
            row += " %.3f | %.2f | %s |" % (statistics.median([w for _, _, w in refs]), ratio, "yes" if same else "NO")
        print(row, flush=True)


def benchmark_mtsp(a, extra):
    """One row per min-max mTSP instance: makespan and gap to the best-known over seeds 1..K."""
    if not os.path.isdir(a.mtsp_dir):
        print("\n(no mtsp instances at %s)" % a.mtsp_dir)
        return
    seeds = list(range(1, a.mtsp_seeds + 1))
    print("\n## Min-max mTSP (closed tours from the depot, seeds %s)" % ", ".join(map(str, seeds)))
    print("| instance | m | wall [s] | %s | best makespan | best-known | mean gap %% | best gap %% | worst gap %% | LB |"
          % ("iterations/s" if a.mode == "enhanced" else "generations/s"))
    print("|---|---|---|---|---|---|---|---|---|---|")
    per_seed = {s: [] for s in seeds}      # gap of every row, per seed
    above_lb = {s: [] for s in seeds}      # gap of the rows whose best-known is above LB
    for name, m, best, lb in best_knowns(a.mtsp_dir):
        runs = [plan(os.path.join(a.mtsp_dir, name + ".tsp"), "--agents", str(m), "--seed", str(s), *extra)
                for s in seeds]
        gaps = [100.0 * (ms - best) / best for ms, _, _ in runs]
        for s, gap in zip(seeds, gaps):
            per_seed[s].append(gap)
            if best > lb * (1 + 1e-9):
                above_lb[s].append(gap)
        wall = statistics.median([w for _, _, w in runs])
        rate = statistics.median([g / w for _, g, w in runs if w > 0])
        print("| %s | %d | %.3f | %.0f | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f |" % (
            name, m, wall, rate, min(ms for ms, _, _ in runs), best, statistics.mean(gaps), min(gaps), max(gaps), lb),
            flush=True)
    means = [statistics.mean(per_seed[s]) for s in seeds]
    print("\nmean gap to best-known: %.2f %% (per seed: %s)" % (
        statistics.mean(means), ", ".join("%.2f" % g for g in means)))
    if above_lb[seeds[0]]:
        means = [statistics.mean(above_lb[s]) for s in seeds]
        print("mean gap on the %d rows above LB: %.2f %% (per seed: %s)" % (
            len(above_lb[seeds[0]]), statistics.mean(means), ", ".join("%.2f" % g for g in means)))


if __name__ == "__main__":
    main()
