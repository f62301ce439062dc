#!/usr/bin/python3
"""Fault benchmarks over whole roslaunch runs (docs/faults.md: prints figures, never judges
speed.

  faults_benchmark.py soak --runs 200 --crash-rate 0.3 [--infra-crash-rate R] [--jobs 2] [--seed 1] [--out DIR]
      Consecutive missions (problem_1 paced at 100 ticks/s, approaches and injected failures 0-2
      in turn, seeds counting up) while a killer SIGKILLs random agent processes of the run: each
      half second after every node is connected, with probability crash-rate / 2 (crash-rate =
      expected kills per wall second), at most 3 - failures per run so the mission stays
      feasible (the generated missions survive any three failures). Counts runs lost (no result, a non-zero exit, a
      timeout), tasks lost (not completed), kills and the crashes the results record.
      --infra-crash-rate R kills the relay, the clock, the planner or the environment the same way (R expected
      kills per wall second, at most 3 per run); they respawn. With --crash-rate 0 every run's
      result must then also equal glocal_sim's for its mission (deterministic model): the runs
      that differ are counted.

  faults_benchmark.py loss --seeds 5 [--losses 0,0.01,0.05,0.1] [--jobs 2] [--out DIR]
      The same missions (problem_1, 2 injected failures, both approaches) at each message_loss:
      makespan, local-repair share, wall time, runs ok.

Each run's processes are found by the run's own GLOCAL_RUN_ID tag (launch_util), never by name.
Results land in DIR (default /tmp/glocal_faults_benchmark): one YAML per run and runs.csv, so an
interrupted benchmark keeps what it finished.
"""
import argparse
import concurrent.futures
import csv
import os
import random
import signal
import statistics
import subprocess
import sys
import threading
import time

import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from launch_util import ROOT, Launch, run_processes  # noqa: E402

LAUNCH = os.path.join(ROOT, "launch", "benchmark.launch")
TIMEOUT_S = 600
STARTED = "environment: every node connected"
# Soak runs are paced (100 ticks per wall second: problem_1 ticks for about 5 s), so the killer
# has a run to act in; a stalled run gives up after 20 s.
SOAK_PARAMS = "clock: {max_rate_hz: 100.0}\nenvironment: {stall_timeout_s: 20.0}\n"


def agent_pids(launch):
    """{node name: pid} of the run's agent nodes still alive."""
    out = {}
    for pid in run_processes(launch.run_id):
        try:
            with open("/proc/%d/cmdline" % pid, "rb") as f:
                args = f.read().split(b"\0")
        except OSError:
            continue
        for a in args:
            if a.startswith(b"__name:=agent_"):
                out[a[len(b"__name:="):].decode()] = pid
    return out


def started(launch):
    """True once the environment has logged that every node is connected. Read from the run's
    rosout.log (written line by line; the launch's own output is block-buffered until the end)."""
    pid = launch.node_pid("environment")
    if pid is None:
        return False
    try:
        with open("/proc/%d/cmdline" % pid, "rb") as f:
            logs = [a[len(b"__log:="):].decode() for a in f.read().split(b"\0") if a.startswith(b"__log:=")]
        with open(os.path.join(os.path.dirname(logs[0]), "rosout.log"), errors="replace") as f:
            return STARTED in f.read()
    except (OSError, IndexError):
        return False


def killer(launch, rate, cap, rng, kills, stop, result):
    """SIGKILLs random agents of `launch` (see the module doc) until `stop` is set. A kill after
    the result file exists (the mission is over) is listed as "late:<node>"."""
    while not stop.is_set() and not started(launch):
        stop.wait(0.2)
    while not stop.is_set() and len(kills) < cap:
        stop.wait(0.5)
        if stop.is_set() or rng.random() >= rate * 0.5:
            continue
        alive = sorted(agent_pids(launch).items())
        alive = [(n, p) for n, p in alive if n not in kills]
        if not alive:
            return
        name, pid = rng.choice(alive)
        late = os.path.exists(result)
        try:
            os.kill(pid, signal.SIGKILL)
            kills.append(("late:" if late else "") + name)
        except OSError:
            pass


INFRASTRUCTURE = ("relay", "clock", "planner", "environment")


def infra_killer(launch, rate, rng, kills, stop, result, nodes=INFRASTRUCTURE):
    """SIGKILLs the run's relay, clock, planner or environment (they respawn) like killer() kills agents, at
    most 3 times a run; each kill is listed as "infra:<node>"."""
    while not stop.is_set() and not started(launch):
        stop.wait(0.2)
    while not stop.is_set() and len(kills) < 3:
        stop.wait(0.5)
        if stop.is_set() or rng.random() >= rate * 0.5 or os.path.exists(result):
            continue
        node = rng.choice(nodes)
        pid = launch.node_pid(node)
        if pid is None:
            continue
        try:
            os.kill(pid, signal.SIGKILL)
            kills.append("infra:" + node)
        except OSError:
            pass


def same_as_sim(approach, failures, seed, result, out_dir, name):
    """Whether the result file equals glocal_sim's for the run's mission, wall time aside."""
    sim_path = os.path.join(out_dir, name + ".sim.yaml")
    mission = os.path.join(ROOT, "config", "missions", "problem_1.yaml")
    s = subprocess.run(["glocal_sim", mission, "--approach", approach, "--failures", str(failures), "--seed", str(seed),
                        "-o", sim_path], capture_output=True, text=True, timeout=120)
    if s.returncode != 0:
        return False
    with open(result) as f, open(sim_path) as g:
        ros, sim = yaml.safe_load(f), yaml.safe_load(g)
    ros.pop("wall_time_s", None)
    sim.pop("wall_time_s", None)
    return ros == sim


def one_run(job, out_dir, params_text=""):
    """Runs one mission; returns its CSV row."""
    name, approach, failures, seed, rate = job["name"], job["approach"], job["failures"], job["seed"], job["rate"]
    result = os.path.join(out_dir, name + ".yaml")
    if os.path.exists(result):
        os.remove(result)
    args = ["mission:=problem_1", "approach:=" + approach, "failures:=%d" % failures, "seed:=%d" % seed,
            "result:=" + result]
    if params_text:
        params = os.path.join(out_dir, name + ".params.yaml")
        with open(params, "w") as f:
            f.write(params_text)
        args.append("params:=" + params)
    row = dict(run=name, approach=approach, failures=failures, seed=seed, status="ok", kills=0, kills_after_end=0,
               infra_kills=0, crashes_recorded=0,
               tasks_lost="", makespan_ticks="", replans_agents="", replans_planner="", wall_s="")
    started = time.time()
    launch = Launch(LAUNCH, args)
    kills, stop = [], threading.Event()
    thread = None
    if rate > 0:
        thread = threading.Thread(target=killer, args=(launch, rate, 3 - failures, random.Random(seed * 7919 + 17),
                                                       kills, stop, result), daemon=True)
        thread.start()
    infra_kills, infra_thread = [], None
    if job.get("infra_rate", 0) > 0:
        infra_thread = threading.Thread(target=infra_killer, args=(launch, job["infra_rate"], random.Random(seed * 104729 + 3),
                                                                   infra_kills, stop, result, job["infra_nodes"]),
                                        daemon=True)
        infra_thread.start()
    try:
        r = launch.wait(TIMEOUT_S)
        code = r.returncode
    except Exception as e:  # noqa: BLE001 - a timeout is a lost run
        code = "timeout (%s)" % type(e).__name__
        with open(os.path.join(out_dir, name + ".log"), "w") as f:
            f.write(getattr(e, "output", "") or "")
    finally:
        stop.set()
        for t in (thread, infra_thread):
            if t:
                t.join()
    row["infra_kills"] = " ".join(k[len("infra:"):] for k in infra_kills)
    row["wall_s"] = "%.1f" % (time.time() - started)
    row["kills"] = len(kills)
    row["kills_after_end"] = sum(k.startswith("late:") for k in kills)
    if code != 0 or not os.path.exists(result):
        row["status"] = "lost: exit %s" % code
        if code != 0 and not str(code).startswith("timeout"):
            with open(os.path.join(out_dir, name + ".log"), "w") as f:
                f.write(r.stdout)
        return row
    with open(result) as f:
        res = yaml.safe_load(f)
    row.update(makespan_ticks=res["makespan_ticks"], replans_agents=res["replans"]["agents"],
               replans_planner=res["replans"]["planner"],
               tasks_lost=res["tasks"]["total"] - res["tasks"]["completed"],
               crashes_recorded=sum(f["cause"] == "crash" for f in res["failures"] or []))
    if row["tasks_lost"] or res.get("aborted"):
        row["status"] = "tasks lost: %s" % res.get("aborted", "")
    elif row["crashes_recorded"] > row["kills"] - row["kills_after_end"]:
        row["status"] = "more crashes recorded than kills"
    elif infra_kills and rate == 0 and not same_as_sim(approach, failures, seed, result, out_dir, name):
        row["status"] = "result differs from glocal_sim's"
    return row


def run_all(jobs, out_dir, n_jobs, params_text=""):
    os.makedirs(out_dir, exist_ok=True)
    rows = []
    csv_path = os.path.join(out_dir, "runs.csv")
    with concurrent.futures.ThreadPoolExecutor(max_workers=n_jobs) as pool, open(csv_path, "w", newline="") as f:
        writer = None
        futures = {pool.submit(one_run, j, out_dir, j.get("params", params_text)): j for j in jobs}
        for k, fut in enumerate(concurrent.futures.as_completed(futures), 1):
            row = fut.result()
            row.update({key: futures[fut][key] for key in ("loss",) if key in futures[fut]})
            if writer is None:
                writer = csv.DictWriter(f, fieldnames=list(row))
                writer.writeheader()
            writer.writerow(row)
            f.flush()
            rows.append(row)
            print("[%d/%d] %s %s kills %s wall %s s" % (k, len(jobs), row["run"], row["status"], row["kills"],
                                                        row["wall_s"]), flush=True)
    return rows


def soak(a):
    jobs = []
    for i in range(a.runs):
        approach = ("glocal", "planner")[i % 2]
        failures = (i // 2) % 3
        jobs.append(dict(name="soak_%03d_%s_f%d" % (i, approach, failures), approach=approach, failures=failures,
                         seed=a.seed + i, rate=a.crash_rate, infra_rate=a.infra_crash_rate, params=SOAK_PARAMS,
                         infra_nodes=a.infra_nodes))
    rows = run_all(jobs, a.out, a.jobs)
    lost = [r for r in rows if r["status"].startswith("lost")]
    tasks_lost = sum(int(r["tasks_lost"] or 0) for r in rows)
    kills = sum(r["kills"] for r in rows)
    late = sum(r["kills_after_end"] for r in rows)
    recorded = sum(r["crashes_recorded"] for r in rows)
    print("\nsoak: %d runs, %d agent processes killed (%d during a mission, %d recorded as crashes in the results "
          "— a kill in the mission's last moments can precede its end; %d after the result was written), %d injected "
          "failures planned; runs lost %d, tasks lost %d, runs with every task done %d; wall %.1f s per run (mean)" % (
              len(rows), kills, kills - late, recorded, late, sum(r["failures"] for r in rows), len(lost), tasks_lost,
              sum(r["status"] == "ok" for r in rows), statistics.mean(float(r["wall_s"]) for r in rows)))
    infra = [k for r in rows for k in r["infra_kills"].split()]
    if a.infra_crash_rate > 0:
        differ = sum(r["status"].startswith("result differs") for r in rows)
        print("soak: infrastructure killed %d times (%s); %s" % (
            len(infra), ", ".join("%s %d" % (n, infra.count(n)) for n in INFRASTRUCTURE),
            "runs whose result differs from glocal_sim's: %d" % differ if a.crash_rate == 0 else
            "results not compared (agents were killed too)"))
    for r in rows:
        if r["status"] != "ok":
            print("  %s: %s" % (r["run"], r["status"]))
    return 0 if all(r["status"] == "ok" for r in rows) else 1


def loss(a):
    losses = [float(x) for x in a.losses.split(",")]
    jobs = []
    for p in losses:
        for approach in ("glocal", "planner"):
            for s in range(a.seeds):
                jobs.append(dict(name="loss_%g_%s_s%d" % (p, approach, s + 1), approach=approach, failures=2,
                                 seed=s + 1, rate=0.0, loss=p, params="message_loss: %r\n" % p))
    rows = run_all(jobs, a.out, a.jobs)
    print("\n| message loss | approach | runs ok | makespan [ticks], mean | local repairs / failures | wall [s], mean |")
    print("|---|---|---|---|---|---|")
    for p in losses:
        for approach in ("glocal", "planner"):
            sel = [r for r in rows if r["loss"] == p and r["approach"] == approach]
            ok = [r for r in sel if r["status"] == "ok"]
            local = sum(int(r["replans_agents"]) for r in ok)
            total = local + sum(int(r["replans_planner"]) for r in ok)
            print("| %g %% | %s | %d/%d | %s | %s | %s |" % (
                p * 100, approach, len(ok), len(sel),
                "%.1f" % statistics.mean(int(r["makespan_ticks"]) for r in ok) if ok else "-",
                "%d/%d = %.0f %%" % (local, total, 100.0 * local / total) if total else "-",
                "%.1f" % statistics.mean(float(r["wall_s"]) for r in ok) if ok else "-"))
    return 0 if all(r["status"] == "ok" for r in rows) else 1


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0], formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="what", required=True)
    s = sub.add_parser("soak", help="missions with random agent crashes")
    s.add_argument("--runs", type=int, default=200)
    s.add_argument("--crash-rate", type=float, default=0.3, help="expected agent kills per wall second of a run")
    s.add_argument("--infra-crash-rate", type=float, default=0.0,
                   help="expected kills of the relay, clock, planner or environment per wall second of a run (default 0)")
    s.add_argument("--infra-nodes", type=lambda t: tuple(n for n in t.split(",") if n), default=INFRASTRUCTURE,
                   help="the nodes --infra-crash-rate kills, comma-separated (default: %s)" % ",".join(INFRASTRUCTURE))
    s.add_argument("--seed", type=int, default=1)
    l_ = sub.add_parser("loss", help="makespan and local-repair share under message loss")
    l_.add_argument("--seeds", type=int, default=5)
    l_.add_argument("--losses", default="0,0.01,0.05,0.1")
    for p in (s, l_):
        p.add_argument("--jobs", type=int, default=2)
        p.add_argument("--out", default="/tmp/glocal_faults_benchmark")
    a = ap.parse_args()
    if a.what == "soak" and not (a.runs > 0 and a.crash_rate >= 0 and a.infra_crash_rate >= 0):
        ap.error("--runs must be > 0, --crash-rate and --infra-crash-rate >= 0")
    if a.what == "soak" and (not a.infra_nodes or any(n not in INFRASTRUCTURE for n in a.infra_nodes)):
        ap.error("--infra-nodes: a comma-separated list of %s, got %r" % (", ".join(INFRASTRUCTURE), ",".join(a.infra_nodes)))
    sys.exit(soak(a) if a.what == "soak" else loss(a))


if __name__ == "__main__":
    main()
