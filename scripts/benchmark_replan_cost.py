#!/usr/bin/python3
"""What a global re-plan costs in mission time, measured (a benchmark: prints figures, judges
nothing; docs/research.md, "The re-plan cost, measured").

For every mission size (tasks) and team size (agents), --seeds generated missions of the paper's
kind (glocal_generate, seed s), each planned by glocal_plan in each --modes (the planner.yaml
defaults: what a run's planner node does); its wall time is what a re-plan of that whole mission
costs. With --ros, one roslaunch run of problem_3 (planner-only, 3 failures) adds what the ROS
path adds on top: from the environment granting the planner lock to the planner publishing the
plan, less the GA's own time (the request, the world state, the publication).

The cost in ticks when a tick is a real second of robot motion (tick_s = 1 s, the wall clock):
ceil(GA wall + ROS overhead). Compared with the break-even costs of results/size_study/report.md
(10 missions per size, 50-1000 tasks, 10 agents): a cost below the break-even is the regime where
planner-only wins.

usage: scripts/benchmark_replan_cost.py [--sizes 50,100,150,300,1000] [--agents 10,30,100]
                                        [--seeds 3] [--modes paper,enhanced] [--ros] [--from-csv]
                                        [--out results/replan_cost_measured]
  -> OUT/runs.csv (one row per plan), OUT/report.md; the table is printed too.
"""
import argparse
import csv
import math
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
from benchmark_planner import plan  # noqa: E402  (glocal_plan and its summary line)

GENERATE = os.path.join(ROOT, "devel", "lib", "glocal_core", "glocal_generate")
TICK_S = 1.0  # a tick of the wall clock: one real second of robot motion


def ints(text):
    return [int(v) for v in text.split(",") if v.strip()]


def measure(sizes, agents, seeds, modes, out_dir):
    rows = []
    with tempfile.TemporaryDirectory() as d:
        for tasks in sizes:
            for a in agents:
                for seed in range(1, seeds + 1):
                    mission = os.path.join(d, "m_%d_%d_%d.yaml" % (tasks, a, seed))
                    g = subprocess.run([GENERATE, "--name", "size_%d_%d" % (tasks, a), "--tasks", str(tasks), "--agents",
                                        str(a), "--seed", str(seed), "-o", mission], capture_output=True, text=True)
                    if g.returncode != 0:
                        sys.exit("glocal_generate: " + g.stderr.strip())
                    for mode in modes:
                        makespan, _, wall = plan(mission, "--mode", mode)
                        rows.append(dict(tasks=tasks, agents=a, seed=seed, mode=mode, wall_s=wall, makespan_s=makespan))
                        print("  %5d tasks %4d agents seed %d %-8s %7.3f s" % (tasks, a, seed, mode, wall), flush=True)
    with open(os.path.join(out_dir, "runs.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=["tasks", "agents", "seed", "mode", "wall_s", "makespan_s"])
        w.writeheader()
        w.writerows(rows)
    return rows


def load(path):
    with open(path) as f:
        return [dict(tasks=int(r["tasks"]), agents=int(r["agents"]), seed=int(r["seed"]), mode=r["mode"],
                     wall_s=float(r["wall_s"]), makespan_s=float(r["makespan_s"])) for r in csv.DictReader(f)]


def ros_overhead():
    """Seconds the ROS path adds to each re-plan of one problem_3 planner-only run (3 failures):
    environment's lock grant to the planner's publication, less the GA's own time."""
    from launch_util import Launch
    launch_file = os.path.join(ROOT, "launch", "benchmark.launch")
    with tempfile.TemporaryDirectory() as d:
        launch = Launch(launch_file, ["mission:=problem_3", "approach:=planner", "failures:=3", "seed:=1",
                                      "output:=screen", "result:=" + os.path.join(d, "r.yaml")])
        out = launch.wait(600).stdout
    stamp = r"\[ INFO\] \[(\d+\.\d+)(?:, [\d.]+)?\]: "
    # The n-th lock granted is served by the n-th re-plan (one at a time: the planner lock).
    locks = [float(t) for t in re.findall(stamp + r"environment: \S+ locked the planner at tick \d+", out)]
    served = re.findall(stamp + r"planner: re-plan \d+ \(from tick \d+\): makespan [0-9.]+ s in ([0-9.]+) s", out)
    overhead = [float(t) - lock - float(ga) for lock, (t, ga) in zip(locks, served)]
    if not overhead or len(locks) != len(served):
        sys.exit("benchmark_replan_cost: %d planner locks and %d re-plans in the ROS run's log" % (len(locks), len(served)))
    return overhead


def break_evens():
    """(tasks, kind) -> (point, low, high, as printed) from the size study's committed report (10
    missions per size, 10 agents; a value beyond the sweep, "> c", is infinite)."""
    path = os.path.join(ROOT, "results", "size_study", "report.md")
    out = {}
    with open(path) as f:
        text = f.read()
    section = text[text.index("| tasks | missions | kind | runs per cost |"):]
    value = lambda v: math.inf if v.startswith(">") else float(v)  # noqa: E731
    for line in section.splitlines()[2:]:
        if not line.startswith("|"):
            break
        cells = [c.strip() for c in line.strip("|").split("|")]
        low, high = cells[5].strip("[]").split(", ")
        out[(int(cells[0]), cells[2])] = (value(cells[4]), value(low), value(high), "%s %s" % (cells[4], cells[5]))
    return out


def fmt_break_even(b):
    return "–" if b is None else b[3]


def report(rows, overhead, modes, out_dir):
    be = break_evens()
    lat = statistics.median(overhead) if overhead else 0.0
    lines = ["# The re-plan cost, measured", "",
             "Produced by `scripts/benchmark_replan_cost.py` on this machine (2 cores); `runs.csv` holds every plan. "
             "GA wall time of a plan of the whole mission (a re-plan plans the unfinished part: this is its upper "
             "bound), median over the seeds; in ticks at tick_s = %.0f s of wall clock: ceil(GA + ROS overhead)." % TICK_S,
             ""]
    if overhead:
        lines += ["ROS overhead (problem_3, planner-only, 3 failures, through roslaunch; lock granted to plan "
                  "published, less the GA): median %.3f s over %d re-plans (%s)." % (
                      lat, len(overhead), ", ".join("%.3f" % v for v in overhead)), ""]
    lines += ["| tasks | agents | " + " | ".join("%s GA [s] | %s [ticks]" % (m, m) for m in modes) +
              " | break-even full [ticks] | break-even partial [ticks] |",
              "|---|---|" + "---|---|" * len(modes) + "---|---|"]
    cells = sorted({(r["tasks"], r["agents"]) for r in rows})
    below = total = 0
    for tasks, a in cells:
        row = []
        for m in modes:
            walls = [r["wall_s"] for r in rows if (r["tasks"], r["agents"], r["mode"]) == (tasks, a, m)]
            wall = statistics.median(walls)
            ticks = math.ceil((wall + lat) / TICK_S)
            row += ["%.3f" % wall, "%d" % ticks]
            if a == 10 and (tasks, "full") in be:
                total += 1
                below += ticks < min(be[(tasks, "full")][1], be[(tasks, "partial")][1])
        bf = be.get((tasks, "full")) if a == 10 else None
        bp = be.get((tasks, "partial")) if a == 10 else None
        lines.append("| %d | %d | %s | %s | %s |" % (tasks, a, " | ".join(row), fmt_break_even(bf), fmt_break_even(bp)))
    lines += ["", "Break-evens: results/size_study/report.md (10 missions per size, 10 agents). Where one was "
              "measured, %d of %d measured costs lie below the lower end of both intervals (full and partial "
              "failures): the regime where planner-only wins. Teams of 30 and 100 agents have no measured "
              "break-even." % (below, total), ""]
    with open(os.path.join(out_dir, "report.md"), "w") as f:
        f.write("\n".join(lines))
    print("\n".join(lines))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sizes", type=ints, default=[50, 100, 150, 300, 1000])
    ap.add_argument("--agents", type=ints, default=[10, 30, 100])
    ap.add_argument("--seeds", type=int, default=3)
    ap.add_argument("--modes", default="paper,enhanced")
    ap.add_argument("--ros", action="store_true", help="measure the ROS overhead in one roslaunch run")
    ap.add_argument("--from-csv", action="store_true", help="report from OUT/runs.csv instead of planning again")
    ap.add_argument("--out", default=os.path.join(ROOT, "results", "replan_cost_measured"))
    a = ap.parse_args()
    modes = [m for m in a.modes.split(",") if m]
    if a.seeds < 1 or not modes or any(m not in ("paper", "enhanced") for m in modes):
        ap.error("--seeds must be >= 1 and --modes a list of paper, enhanced")
    os.makedirs(a.out, exist_ok=True)
    started = time.time()
    rows = load(os.path.join(a.out, "runs.csv")) if a.from_csv else measure(a.sizes, a.agents, a.seeds, modes, a.out)
    overhead = ros_overhead() if a.ros else []
    report(rows, overhead, modes, a.out)
    print("benchmark_replan_cost: %d plans in %.0f s; %s/report.md" % (len(rows), time.time() - started, a.out))


if __name__ == "__main__":
    main()
