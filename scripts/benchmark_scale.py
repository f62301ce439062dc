#!/usr/bin/python3
"""Scale benchmark (not a test): the whole system through roslaunch at 10 to 1000 agents.

For each team size N it generates a mission of 10 N tasks (glocal_generate --capabilities 4
--failure-margin 3 --seed 5, as docs/scale.md says) and runs benchmark.launch with 3 failures,
seed 1, on a private master, one run at a time, for each transport asked for:

  processes-full   one agent_node process per agent, every world update a keyframe (each agent
                   reads the whole world every tick: the cost before world state updates)
  processes-delta  one process per agent, world updates as deltas (the default)
  nodelets-full    every agent a nodelet in one agents_node (nodelets:=true), keyframes only
  nodelets-delta   nodelets and deltas

It prints a Markdown table and, with --csv, writes the same rows:

  launch-to-exit [s]   roslaunch started .. roslaunch exited (master start-up and shutdown included)
  start-up [s]         roslaunch started .. the clock's tick 0 (every node up and linked)
  ticks                the run's makespan [ticks]
  per tick [ms]        tick 0 .. mission complete, divided by the ticks
  peak memory [MiB]    the largest sum of resident memory of the run's processes (sampled every 0.5 s)
  result               the result file's digest (wall time aside): equal digests, equal results

One process per agent is not run above --max-processes agents (1000 processes do not fit here).
The planner rows give the largest team below 200 agents (both modes, glocal_plan, plan 0).
--plot PNG draws per-tick cost and start-up against the team size, one line per transport;
--plot-from CSV draws it from a CSV this wrote, --table-from CSV prints its table, without running anything.

usage: scripts/benchmark_scale.py [--agents 10,30,100,200] [--transports LIST] [--out DIR]
                                  [--csv CSV] [--plot PNG] [--plot-from CSV] [--max-processes N]
                                  [--stall-timeout S] [--agent-timeout S] [--no-planner]
                                  [--enhanced-limit S]
"""
import argparse
import csv
import hashlib
import os
import re
import subprocess
import sys
import threading
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from launch_util import DEVEL, ROOT, Launch, run_processes  # noqa: E402

TRANSPORTS = {"processes-full": (False, 1), "processes-delta": (False, None), "nodelets-full": (True, 1),
              "nodelets-delta": (True, None)}  # name: (nodelets, world_keyframe_period_ticks or the default)
COLUMNS = ["transport", "agents", "tasks", "wall_s", "startup_s", "ticks", "per_tick_ms", "peak_mib", "result"]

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


class MemorySampler:
    """The largest sum of VmRSS over the run's processes (found by its GLOCAL_RUN_ID), every 0.5 s."""

    def __init__(self, run_id):
        self.run_id, self.peak_kib, self.done = run_id, 0, threading.Event()
        self.thread = threading.Thread(target=self.sample, daemon=True)
        self.thread.start()

    def sample(self):
        while not self.done.wait(0.5):
            total = 0
            for pid in run_processes(self.run_id):
                try:
                    with open("/proc/%d/status" % pid) as f:
                        total += next((int(line.split()[1]) for line in f if line.startswith("VmRSS:")), 0)
                except (OSError, ValueError):
                    pass  # ended meanwhile
            self.peak_kib = max(self.peak_kib, total)

    def stop(self):
        self.done.set()
        self.thread.join()
        return self.peak_kib / 1024.0


def digest(path):
    with open(path) as f:
        return hashlib.sha1("".join(line for line in f if not line.startswith("wall_time_s:")).encode()).hexdigest()[:12]


def run_system(n, mission, out_dir, transport="processes-delta", stall_timeout_s=None, agent_timeout_s=None):
    nodelets, period = TRANSPORTS[transport]
    result = os.path.join(out_dir, "scale_%d_%s_result.yaml" % (n, transport))
    args = ["mission:=" + mission, "agents:=%d" % n, "failures:=3", "seed:=1", "output:=screen", "result:=" + result,
            "nodelets:=%s" % str(nodelets).lower()]
    environment = {}
    if period is not None:
        environment["world_keyframe_period_ticks"] = period
    if stall_timeout_s is not None:
        environment["stall_timeout_s"] = stall_timeout_s
    if agent_timeout_s is not None:
        environment["agent_timeout_s"] = agent_timeout_s
    if environment:
        overlay = os.path.join(out_dir, "overlay_%d_%s.yaml" % (n, transport))
        with open(overlay, "w") as f:
            f.write("environment: {%s}\n" % ", ".join("%s: %r" % kv for kv in sorted(environment.items())))
        args.append("params:=" + overlay)
    start = time.time()
    launch = Launch(os.path.join(ROOT, "launch", "benchmark.launch"), args)
    memory = MemorySampler(launch.run_id)
    r = launch.wait(timeout=1800)
    wall = time.time() - start
    peak = memory.stop()
    done = DONE.search(r.stdout)
    tick0, end = stamp_of(r.stdout, TICK0), stamp_of(r.stdout, "complete: makespan")
    if r.returncode != 0 or not done or tick0 is None or end is None or not os.path.exists(result):
        tail = "\n".join(r.stdout.splitlines()[-15:])
        sys.exit("benchmark_scale: the %d-agent run failed (exit %d):\n%s" % (n, r.returncode, tail))
    ticks = int(done.group(1))
    return {"transport": transport, "agents": n, "tasks": 10 * n, "wall_s": round(wall, 1),
            "startup_s": round(tick0 - start, 1), "ticks": ticks, "per_tick_ms": round(1000.0 * (end - tick0) / ticks, 1),
            "peak_mib": round(peak), "result": digest(result)}


def plan(mission, *extra):
    r = subprocess.run([os.path.join(DEVEL, "lib", "glocal_planner", "glocal_plan"), mission, *extra],
                       capture_output=True, text=True)
    m = PLAN_SUMMARY.search(r.stdout)
    if r.returncode != 0 or not m:
        sys.exit("benchmark_scale: glocal_plan failed: " + (r.stderr or r.stdout).strip())
    return float(m.group(1)), float(m.group(2))


HEADER = ("| transport | agents | tasks | launch-to-exit [s] | start-up [s] | ticks | per tick [ms] | peak memory [MiB] "
          "| result |\n|---|---|---|---|---|---|---|---|---|")


def table_row(row):
    return "| %s | %d | %d | %.1f | %.1f | %d | %.1f | %d | %s |" % tuple(
        conv(row[c]) for conv, c in zip((str, int, int, float, float, int, float, int, str), COLUMNS))


def plot(rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 2, figsize=(10, 3.8))
    for transport in TRANSPORTS:
        mine = sorted((r for r in rows if r["transport"] == transport), key=lambda r: int(r["agents"]))
        if not mine:
            continue
        xs = [int(r["agents"]) for r in mine]
        ax[0].plot(xs, [float(r["per_tick_ms"]) for r in mine], "o-", label=transport)
        ax[1].plot(xs, [float(r["startup_s"]) for r in mine], "o-", label=transport)
    ax[0].set(xlabel="agents (10 tasks each)", ylabel="per tick [ms]", title="one tick", xscale="log", yscale="log")
    ax[1].set(xlabel="agents (10 tasks each)", ylabel="start-up [s]", title="launch to tick 0", xscale="log")
    for a in ax:
        a.grid(alpha=0.3)
    ax[0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    print("\n(plot: %s)" % path)


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--agents", default="10,30,100,200", help="team sizes, comma-separated")
    p.add_argument("--transports", default=",".join(TRANSPORTS), help="comma-separated, of: " + ", ".join(TRANSPORTS))
    p.add_argument("--out", default="/tmp/glocal_scale", help="folder for the missions and result files")
    p.add_argument("--csv", help="write the rows here too")
    p.add_argument("--plot", help="write a PNG of per-tick cost and start-up against the team size")
    p.add_argument("--plot-from", help="draw --plot from this CSV (written by --csv) and run nothing")
    p.add_argument("--table-from", help="print the table of this CSV (written by --csv) and run nothing")
    p.add_argument("--max-processes", type=int, default=300, help="largest team run one process per agent")
    p.add_argument("--stall-timeout", type=float, help="environment/stall_timeout_s for every run [s] (a 1000-agent "
                   "start-up takes longer than the default 60 s)")
    p.add_argument("--agent-timeout", type=float, help="environment/agent_timeout_s for every run [s] (1000 agents on "
                   "2 cores delay their heartbeats past the default 5 s during start-up)")
    p.add_argument("--no-planner", action="store_true", help="skip the planner rows")
    p.add_argument("--enhanced-limit", type=float, default=5.0, help="time limit of the enhanced planner row [s]")
    args = p.parse_args(argv)
    if args.table_from:
        with open(args.table_from) as f:
            print(HEADER)
            for row in csv.DictReader(f):
                print(table_row(row))
        return 0
    if args.plot_from:
        if not args.plot:
            p.error("--plot-from needs --plot")
        with open(args.plot_from) as f:
            plot(list(csv.DictReader(f)), args.plot)
        return 0
    sizes = [int(x) for x in args.agents.split(",") if x.strip()]
    transports = [t for t in args.transports.split(",") if t.strip()]
    unknown = [t for t in transports if t not in TRANSPORTS]
    if unknown:
        p.error("--transports: unknown %s (known: %s)" % (", ".join(unknown), ", ".join(TRANSPORTS)))
    os.makedirs(args.out, exist_ok=True)
    rows = []
    print(HEADER)
    for n in sizes:
        for transport in transports:
            if transport.startswith("processes") and n > args.max_processes:
                continue
            row = run_system(n, generate(n, args.out), args.out, transport, args.stall_timeout, args.agent_timeout)
            rows.append(row)
            print(table_row(row), flush=True)
            if args.csv:  # after each run: an interrupted benchmark keeps the rows it has
                with open(args.csv, "w", newline="") as f:
                    w = csv.DictWriter(f, COLUMNS)
                    w.writeheader()
                    w.writerows(rows)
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
        plot(rows, args.plot)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
