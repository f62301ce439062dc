#!/usr/bin/python3
"""Compare two benchmark grids run by run (e.g. --backend sim against the committed ROS grid).

  scripts/compare_runs.py results/paper_grid/runs.csv /tmp/sim_grid/runs.csv

A run is matched by (instance, failures, approach, run, re-plan cost, failure kind; an empty cost
is the config's, and matches only an empty one) and counts as identical when its seed,
status, makespan, re-plan counts and executions agree (wall time aside). Prints one line per
differing run and a summary; exit 1 if any run present in both differs.
"""
import argparse
import csv
import sys

FIELDS = ["seed", "status", "makespan_ticks", "replans_planner", "replans_agents", "executions"]


def load(path):
    with open(path) as f:
        return {(r["instance"], r["failures"], r["approach"], r["run"], r.get("replan_ticks") or "",
                 r.get("failure_kind") or "full"): r for r in csv.DictReader(f)}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("reference", help="runs.csv of the reference grid")
    ap.add_argument("other", help="runs.csv of the grid to compare")
    a = ap.parse_args()
    ref, other = load(a.reference), load(a.other)
    common = sorted(set(ref) & set(other), key=lambda k: (int(k[0]), int(k[1]), k[2], int(k[3])))
    differ = 0
    for k in common:
        diffs = [(f, ref[k][f], other[k][f]) for f in FIELDS if ref[k][f] != other[k][f]]
        if diffs:
            differ += 1
            print("differs: problem_%s, %s failures, %s, run %s%s%s: %s" % (
                k[0], k[1], k[2], k[3], ", re-plan %s ticks" % k[4] if k[4] else "",
                ", %s failures" % k[5] if k[5] != "full" else "", ", ".join("%s %s vs %s" % d for d in diffs)))
    print("compare_runs: %d runs in both, %d identical, %d differ (%d only in %s, %d only in %s)" % (
        len(common), len(common) - differ, differ, len(set(ref) - set(other)), a.reference,
        len(set(other) - set(ref)), a.other))
    return 1 if differ else 0


if __name__ == "__main__":
    sys.exit(main())
