#!/usr/bin/python3
"""Planner benchmark (not a test): wall time and makespan of glocal_plan at the paper's settings.

Prints one row per plan for problems 1-3 (several seeds: median wall time) and for every
min-max mTSP instance in shared/benchmarks/mtsp (gap to the best-known value).

usage: scripts/benchmark_planner.py [--seeds N] [--mtsp-dir DIR] [--mode paper] [--time-limit S]
"""
import argparse
import os
import re
import statistics
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PLAN = os.environ.get("GLOCAL_PLAN", os.path.join(ROOT, "devel", "lib", "glocal_planner", "glocal_plan"))
SUMMARY = re.compile(r"makespan ([0-9.]+) s .* (\d+) (?:generations|iterations).* wall ([0-9.]+) s")


def plan(mission, *extra):
    r = subprocess.run([PLAN, mission, *extra], capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit("glocal_plan failed on %s: %s" % (mission, r.stderr.strip()))
    m = SUMMARY.search(r.stdout)
    if not m:
        sys.exit("unexpected glocal_plan output: " + r.stdout)
    return float(m.group(1)), int(m.group(2)), float(m.group(3))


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
    ap.add_argument("--mtsp-dir", default=os.path.join(ROOT, "..", "shared", "benchmarks", "mtsp"))
    ap.add_argument("--mode", default="paper")
    ap.add_argument("--time-limit", type=float, default=0.0, help="seconds per plan, 0 = paper's 5000 generations")
    a = ap.parse_args()
    extra = ["--mode", a.mode] + (["--time-limit", str(a.time_limit)] if a.time_limit > 0 else [])

    print("## Benchmark problems (10 agents, population 500, 5000 generations, mode %s)" % a.mode)
    rate = "iterations/s" if a.mode == "enhanced" else "generations/s"
    print("| problem | tasks | seeds | median wall [s] | %s | median makespan [s] | best makespan [s] |" % rate)
    print("|---|---|---|---|---|---|---|")
    for i, tasks in ((1, 50), (2, 100), (3, 150)):
        runs = [plan(os.path.join(ROOT, "config", "missions", "problem_%d.yaml" % i), "--seed", str(s), *extra)
                for s in range(1, a.seeds + 1)]
        walls = [w for _, _, w in runs]
        spans = [ms for ms, _, _ in runs]
        speed = statistics.median([g / w for _, g, w in runs if w > 0])
        print("| problem_%d | %d | %d | %.3f | %.0f | %.1f | %.1f |" % (
            i, tasks, a.seeds, statistics.median(walls), speed, statistics.median(spans), min(spans)), flush=True)

    if not os.path.isdir(a.mtsp_dir):
        print("\n(no mtsp instances at %s)" % a.mtsp_dir)
        return
    print("\n## Min-max mTSP (closed tours from the depot, seed 1)")
    print("| instance | m | wall [s] | %s | makespan | best-known | gap %% | LB |" % rate)
    print("|---|---|---|---|---|---|---|---|")
    gaps = []
    for name, m, best, lb in best_knowns(a.mtsp_dir):
        ms, gens, wall = plan(os.path.join(a.mtsp_dir, name + ".tsp"), "--agents", str(m), "--seed", "1", *extra)
        gap = 100.0 * (ms - best) / best
        gaps.append(gap)
        print("| %s | %d | %.3f | %.0f | %.2f | %.2f | %.1f | %.2f |" % (
            name, m, wall, gens / wall if wall > 0 else 0, ms, best, gap, lb), flush=True)
    print("\nmean gap to best-known: %.1f %%" % statistics.mean(gaps))


if __name__ == "__main__":
    main()
