#!/usr/bin/python3
"""Scale benchmark (not a test): the whole system through roslaunch at 10, 30, 100 and 200 agents.

For each team size N it generates a mission of 10 N tasks (glocal_generate --capabilities 4
--failure-margin 3 --seed 5, as docs/scale.md says), runs benchmark.launch with 3 failures on
a private master, one run at a time, and prints a Markdown table:

  launch-to-exit [s]   roslaunch started .. roslaunch exited (master start-up and shutdown included)
  start-up [s]         roslaunch started .. the clock's tick 0 (every node up and linked)
  ticks                the run's makespan [ticks]
  per tick [ms]        tick 0 .. mission complete, divided by the ticks

and the planner at the largest team below 200 agents (both modes, glocal_plan, plan 0 of the
mission). --plot PNG draws start-up and per-tick cost against the team size.

usage: scripts/benchmark_scale.py [--agents 10,30,100,200] [--out DIR] [--plot PNG]
                                  [--no-planner] [--enhanced-limit S]
"""
import argparse
import os
import re
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from launch_util import DEVEL, ROOT, Launch  # noqa: E402

STAMP = re.compile(r"\[ ?INFO\] \[(\d+\.\d+)(?:, [0-9.]+)?\]: ")
TICK0 = "clock: initial plan and all participants ready, tick 0"
DONE = re.compile(r"environment: mission \S+ complete: makespan (\d+) ticks")
PLAN_SUMMARY = re.compile(r"makespan ([0-9.]+) s.* wall ([0-9.]+) s")


def generate(n, out_dir):
    path = os.path.join(out_dir, "scale_%d.yaml" % n)
    if not os.path.exists(path):
        subprocess.run([os.path.join(DEVEL, "lib", "glocal_core", "glocal_generate"), "--name", "scale_%d" % n,
                        "--tasks", str(10 * n), "--agents", str(n), "--capabilities", "4", "--failure-margin", "3",
                        "--seed", "5", "-o", path], check=True, stdout=subprocess.DEVNULL)
    return path


def stamp_of(out, marker):
    for line in out.splitlines():
        if marker in line:
            m = STAMP.search(line)
            if m:
                return float(m.group(1))
    return None


def run_system(n, mission, out_dir):
    result = os.path.join(out_dir, "scale_%d_result.yaml" % n)
    start = time.time()
    launch = Launch(os.path.join(ROOT, "launch", "benchmark.launch"),
                    ["mission:=" + mission, "agents:=%d" % n, "failures:=3", "seed:=1", "output:=screen",
                     "result:=" + result])
    r = launch.wait(timeout=900)
    wall = time.time() - start
    done = DONE.search(r.stdout)
    tick0, end = stamp_of(r.stdout, TICK0), stamp_of(r.stdout, "complete: makespan")
    if r.returncode != 0 or not done or tick0 is None or end is None or not os.path.exists(result):
        tail = "\n".join(r.stdout.splitlines()[-15:])
        sys.exit("benchmark_scale: the %d-agent run failed (exit %d):\n%s" % (n, r.returncode, tail))
    ticks = int(done.group(1))
    return {"agents": n, "tasks": 10 * n, "wall": wall, "startup": tick0 - start, "ticks": ticks,
            "per_tick_ms": 1000.0 * (end - tick0) / ticks}


def plan(mission, *extra):
    r = subprocess.run([os.path.join(DEVEL, "lib", "glocal_planner", "glocal_plan"), mission, *extra],
                       capture_output=True, text=True)
    m = PLAN_SUMMARY.search(r.stdout)
    if r.returncode != 0 or not m:
        sys.exit("benchmark_scale: glocal_plan failed: " + (r.stderr or r.stdout).strip())
    return float(m.group(1)), float(m.group(2))


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--agents", default="10,30,100,200", help="team sizes, comma-separated")
    p.add_argument("--out", default="/tmp/glocal_scale", help="folder for the missions and result files")
    p.add_argument("--plot", help="write a PNG of start-up time and per-tick cost against the team size")
    p.add_argument("--no-planner", action="store_true", help="skip the planner rows")
    p.add_argument("--enhanced-limit", type=float, default=5.0, help="time limit of the enhanced planner row [s]")
    args = p.parse_args(argv)
    sizes = [int(x) for x in args.agents.split(",") if x.strip()]
    os.makedirs(args.out, exist_ok=True)
    rows = []
    print("| agents | tasks | launch-to-exit [s] | start-up [s] | ticks | per tick [ms] |")
    print("|---|---|---|---|---|---|")
    for n in sizes:
        row = run_system(n, generate(n, args.out), args.out)
        rows.append(row)
        print("| %d | %d | %.1f | %.1f | %d | %.1f |" % (n, row["tasks"], row["wall"], row["startup"], row["ticks"],
                                                         row["per_tick_ms"]), flush=True)
    if not args.no_planner:
        n = max([s for s in sizes if s < 200] or sizes)
        mission = generate(n, args.out)
        print()
        print("| planner (%d tasks x %d agents) | makespan [s] | wall [s] |" % (10 * n, n))
        print("|---|---|---|")
        span, wall = plan(mission, "--mode", "paper")
        print("| paper (population 500, 5000 generations) | %.1f | %.2f |" % (span, wall), flush=True)
        span, wall = plan(mission, "--mode", "enhanced", "--time-limit", "%g" % args.enhanced_limit)
        print("| enhanced, time limit %g s | %.1f | %.2f |" % (args.enhanced_limit, span, wall), flush=True)
    if args.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(1, 2, figsize=(9, 3.5))
        xs = [r["agents"] for r in rows]
        ax[0].plot(xs, [r["startup"] for r in rows], "o-")
        ax[0].set(xlabel="agents", ylabel="start-up [s]", title="launch to tick 0")
        ax[1].plot(xs, [r["per_tick_ms"] for r in rows], "o-", color="tab:orange")
        ax[1].set(xlabel="agents", ylabel="per tick [ms]", title="one tick, 10 tasks per agent")
        for a in ax:
            a.grid(alpha=0.3)
        fig.tight_layout()
        fig.savefig(args.plot, dpi=110)
        print("\n(plot: %s)" % args.plot)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
