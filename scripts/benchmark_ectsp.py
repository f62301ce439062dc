#!/usr/bin/python3
"""ECTSP benchmark (not a test): glocal_plan on the authors' ten instances, both modes.

Plans every instance of benchmarks/ectsp/ in paper mode and in enhanced mode, each with the same
wall-clock limit (10 s by default; paper mode runs generations until the limit), then checks every
plan with this script's own reading of the instance files -- not glocal_core's: each city exactly
once, only by a salesperson with its colour, every Precede pair on one salesperson and in order --
and recomputes the objective (max_k C_k + 0.1 * sum_k C_k, routes ending at the nearest
destination depot). It prints objective, gap to the best-known, and wall time per instance and
mode, and the mean gap per mode. A plan better than the best-known is copied to --save (default
results/ectsp/) so it can be committed.

usage: scripts/benchmark_ectsp.py [--time-limit S] [--seed N] [--modes paper,enhanced]
                                  [--instances 0,1,...] [--save DIR]
"""
import argparse
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile

import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PLAN = os.environ.get("GLOCAL_PLAN", os.path.join(ROOT, "devel", "lib", "glocal_planner", "glocal_plan"))
ECTSP = os.path.join(ROOT, "benchmarks", "ectsp")
SUMMARY = re.compile(r"makespan ([0-9.]+) s, objective ([0-9.]+) .* wall ([0-9.]+) s")
W_MAX, W_SUM = 1.0, 0.1


def rows(path):
    with open(path) as f:
        lines = [line.split() for line in f.read().splitlines()[1:]]
    return [r for r in lines if r]


def read_instance(k):
    """Cities, salespersons, depots of instance k, straight from the text files."""
    folder = os.path.join(ECTSP, "instance_%d" % k)
    cities = {}
    for r in rows(os.path.join(folder, "Cities_%d.txt" % k)):
        cities[int(r[0])] = dict(x=float(r[1]), y=float(r[2]), duration=float(r[3]), color=int(r[4]), after=int(r[5]))
    persons = {}
    for r in rows(os.path.join(folder, "Salespersons_%d.txt" % k)):
        persons[int(r[0])] = dict(x=float(r[1]), y=float(r[2]), colors={int(c) for c in r[3:-2]}, v=float(r[-2]))
    depots = [(float(r[1]), float(r[2])) for r in rows(os.path.join(folder, "Depots_%d.txt" % k))]
    return cities, persons, depots


def best_knowns():
    table = {}
    with open(os.path.join(ECTSP, "README.md")) as f:
        for line in f:
            cells = [c.strip() for c in line.strip().strip("|").split("|")]
            if len(cells) == 6 and cells[0].isdigit():
                table[int(cells[0])] = float(cells[5].split()[0])
    return table


def check(k, plan_path):
    """The plan's objective by this script's own rules; exits on any broken rule."""
    cities, persons, depots = read_instance(k)
    with open(plan_path) as f:
        plan = yaml.safe_load(f)
    seen = {}
    times = []
    for name, route in plan["assignments"].items():
        p = persons[int(name.split("_")[1])]
        x, y, t = p["x"], p["y"], 0.0
        for i, city in enumerate(route):
            c = int(city.split("_")[1])
            if c in seen:
                sys.exit("instance %d: city %d planned twice" % (k, c))
            seen[c] = (name, i)
            if cities[c]["color"] not in p["colors"]:
                sys.exit("instance %d: %s cannot do city %d (colour %d)" % (k, name, c, cities[c]["color"]))
            t += math.hypot(cities[c]["x"] - x, cities[c]["y"] - y) / p["v"] + cities[c]["duration"]
            x, y = cities[c]["x"], cities[c]["y"]
        t += min(math.hypot(dx - x, dy - y) for dx, dy in depots) / p["v"]
        times.append(t)
    for name in persons:  # salespersons without a route still drive to a depot
        if "salesperson_%d" % name not in plan["assignments"]:
            p = persons[name]
            times.append(min(math.hypot(dx - p["x"], dy - p["y"]) for dx, dy in depots) / p["v"])
    if len(seen) != len(cities):
        sys.exit("instance %d: %d of %d cities planned" % (k, len(seen), len(cities)))
    for c, city in cities.items():
        if city["after"] >= 0:
            a, b = seen[c], seen[city["after"]]
            if a[0] != b[0] or a[1] >= b[1]:
                sys.exit("instance %d: city %d must come before city %d on one salesperson" % (k, c, city["after"]))
    return W_MAX * max(times) + W_SUM * sum(times)


def run(k, mode, args, out):
    cmd = [PLAN, os.path.join(ECTSP, "instance_%d" % k), "--mode", mode, "--time-limit", str(args.time_limit),
           "--seed", str(args.seed), "-o", out]
    if mode == "paper":
        cmd += ["--generations", "100000000"]  # the time limit ends the run
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit("glocal_plan failed on instance %d: %s" % (k, r.stderr.strip()))
    m = SUMMARY.search(r.stdout)
    if not m:
        sys.exit("unexpected glocal_plan output: " + r.stdout)
    reported, wall = float(m.group(2)), float(m.group(3))
    checked = check(k, out)
    if abs(checked - reported) > 1e-6 * checked + 0.01:
        sys.exit("instance %d %s: glocal_plan says %.2f, the check gives %.2f" % (k, mode, reported, checked))
    return checked, wall


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--time-limit", type=float, default=10.0, help="seconds per instance and mode (default 10)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--modes", default="paper,enhanced")
    ap.add_argument("--instances", default=",".join(str(k) for k in range(10)))
    ap.add_argument("--save", default=os.path.join(ROOT, "results", "ectsp"),
                    help="where plans better than the best-known go (default results/ectsp)")
    args = ap.parse_args()
    modes = args.modes.split(",")
    instances = [int(k) for k in args.instances.split(",")]
    known = best_knowns()
    head = "| instance | cities | m | best known |"
    for mode in modes:
        head += " %s objective | gap %% | wall [s] |" % mode
    print(head)
    print("|" + "---|" * (4 + 3 * len(modes)))
    gaps = {mode: [] for mode in modes}
    better = []
    with tempfile.TemporaryDirectory() as tmp:
        for k in instances:
            cities, persons, _ = read_instance(k)
            line = "| %d | %d | %d | %.1f |" % (k, len(cities), len(persons), known[k])
            for mode in modes:
                out = os.path.join(tmp, "%s_%d.yaml" % (mode, k))
                objective, wall = run(k, mode, args, out)
                gap = 100.0 * (objective - known[k]) / known[k]
                gaps[mode].append(gap)
                line += " %.1f | %+.2f | %.1f |" % (objective, gap, wall)
                # Better beyond the listing's rounding (about +-1): worth keeping.
                if objective < known[k] - 1.0:
                    os.makedirs(args.save, exist_ok=True)
                    kept = os.path.join(args.save, "instance_%d_%s.yaml" % (k, mode))
                    shutil.copy(out, kept)
                    better.append("instance %d, %s: %.1f < %.1f (%s)" % (k, mode, objective, known[k], os.path.relpath(kept, ROOT)))
            print(line, flush=True)
    print()
    for mode in modes:
        print("%s: mean gap %+.2f %% over %d instances" % (mode, sum(gaps[mode]) / len(gaps[mode]), len(gaps[mode])))
    for b in better:
        print("better than the best-known: " + b)


if __name__ == "__main__":
    main()
