#!/usr/bin/python3
"""Run the paper's benchmark grid through the real ROS nodes (paper section VII).

Every run is one `roslaunch launch/benchmark.launch` on its own ROS master port, so --jobs 2
runs two at once (--backend ros, the default). --backend sim runs each through glocal_sim instead
(the same cores in one process, no ROS master: the same result for the deterministic re-plan model
and reply_policy all, in a fraction of the time — for sweeps). Each finished run is appended to DIR/runs.csv at once; a second call with the
same --out skips the runs already there, so an interrupted grid resumes and loses nothing.
Afterwards the report and figures are (re)built by scripts/analyze.py.

  scripts/benchmark.py --instances 1,2,3 --failures 0,1,2,3 --approaches planner,glocal \\
                       --runs 30 --jobs 2 --seed 1 --out results/paper_grid

The regime study (docs/research.md sweeps the re-plan cost and the failure kind too:

  scripts/benchmark.py --backend sim --approaches planner,glocal,agents,adaptive --failures 1,2,3 \\
                       --replan-ticks 2,5,10,20,40,60,100 --failure-kinds full,partial --runs 30 \\
                       --jobs 2 --out results/regime_sweep/deterministic

Every run of one (instance, failures, run) meets the same seed, whatever its approach, re-plan
cost or failure kind (common random numbers: the paired differences are the approaches').
"""
import argparse
import concurrent.futures
import csv
import os
import subprocess
import sys
import threading
import time

import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, HERE)
from launch_util import roslaunch  # noqa: E402

# replan_ticks and failure_kind came later: a runs.csv without them is read as "" (the config's
# replan_ticks) and "full", and rewritten with them the next time a run is added.
COLUMNS = ["instance", "failures", "approach", "run", "seed", "status", "makespan_ticks", "replans_planner",
           "replans_agents", "executions", "wall_time_s", "replan_ticks", "failure_kind"]
APPROACHES = ("planner", "glocal", "agents", "adaptive")
FAILURE_KINDS = ("full", "partial", "mixed")


def int_list(text):
    return [int(x) for x in text.split(",") if x]


def run_seed(base, instance, failures, run):
    """One seed per (instance, failures, run), shared by both approaches so they meet the same draws."""
    return base * 100000 + instance * 10000 + failures * 1000 + run


def key(row):
    return (int(row["instance"]), int(row["failures"]), row["approach"], int(row["run"]),
            str(row.get("replan_ticks") or ""), row.get("failure_kind") or "full")


def save_log(out_dir, result_path, text):
    """A failed run's whole roslaunch output, next to the results: DIR/logs/<run>.log."""
    logs = os.path.join(out_dir, "logs")
    os.makedirs(logs, exist_ok=True)
    if isinstance(text, bytes):
        text = text.decode(errors="replace")
    with open(os.path.join(logs, os.path.basename(result_path)[:-len(".yaml")] + ".log"), "w") as f:
        f.write(text)


# GLOCAL_SIM, GLOCAL_SIM_CONFIG: another glocal_sim binary and config folder (e.g. copies, so that
# a long sweep is not disturbed by a rebuild or an edit of config/).
SIM = os.environ.get("GLOCAL_SIM") or os.path.join(ROOT, "devel", "lib", "glocal_sim", "glocal_sim")
SIM_CONFIG = os.environ.get("GLOCAL_SIM_CONFIG", "")
MISSIONS = os.path.join(ROOT, "config", "missions")  # problem_<instance>.yaml; --missions names another folder


def simulate(mission, approach, failures, seed, result_path, params, timeout, replan_ticks="", failure_kind="full"):
    """One run through glocal_sim; returns a CompletedProcess like roslaunch()."""
    cmd = [SIM, mission, "--approach", approach, "--failures", str(failures), "--seed", str(seed), "-o", result_path,
           "--failure-kind", failure_kind]
    if replan_ticks:
        cmd += ["--replan-ticks", str(replan_ticks)]
    if SIM_CONFIG:
        cmd += ["--config-dir", SIM_CONFIG]
    if params:
        cmd += ["--params", params]
    return subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, stdin=subprocess.DEVNULL)


def run_one(job, out_dir, timeout, params, backend="ros", missions=MISSIONS):
    instance, failures, approach, run, replan_ticks, failure_kind, seed = job
    mission = os.path.join(missions, "problem_%d.yaml" % instance)
    name = "p%d_f%d_%s_r%02d" % (instance, failures, approach, run)
    if replan_ticks:
        name += "_rt%s" % replan_ticks
    if failure_kind != "full":
        name += "_" + failure_kind
    result_path = os.path.join(out_dir, "results", name + ".yaml")
    if os.path.exists(result_path):
        os.remove(result_path)
    args = ["mission:=" + mission, "approach:=" + approach, "failures:=%d" % failures,
            "seed:=%d" % seed, "result:=" + result_path, "failure_kind:=" + failure_kind]
    if replan_ticks:
        args.append("replan_ticks:=%s" % replan_ticks)
    if params:
        args.append("params:=" + params)
    row = dict(instance=instance, failures=failures, approach=approach, run=run, seed=seed, status="ok",
               makespan_ticks="", replans_planner="", replans_agents="", executions="", wall_time_s="",
               replan_ticks=replan_ticks, failure_kind=failure_kind)
    started = time.time()
    try:
        if backend == "sim":
            r = simulate(mission, approach, failures, seed, result_path, params, timeout, replan_ticks, failure_kind)
        else:
            r = roslaunch(os.path.join(ROOT, "launch", "benchmark.launch"), args, timeout)
    except subprocess.TimeoutExpired as e:
        save_log(out_dir, result_path, (e.stdout or "") + (e.stderr or ""))
        row["status"] = "failed:timeout after %ds" % timeout
        row["wall_time_s"] = "%.2f" % (time.time() - started)
        return row
    row["wall_time_s"] = "%.2f" % (time.time() - started)
    if not os.path.exists(result_path):
        save_log(out_dir, result_path, r.stdout + r.stderr)
        lines = (r.stdout + r.stderr).strip().splitlines()
        why = [x for x in lines if "glocal_check" in x or "glocal_sim" in x or "FATAL" in x or "RLException" in x] or lines[-1:] or ["no output"]
        row["status"] = "failed:exit %d, no result (%s)" % (r.returncode, why[0].strip()[:160].replace(",", ";"))
        return row
    with open(result_path) as f:
        res = yaml.safe_load(f)
    if res.get("aborted"):  # the run ended early; the file holds what it finished, and why
        save_log(out_dir, result_path, r.stdout + r.stderr)
        row["status"] = "failed:%d/%d tasks, %s" % (res["tasks"]["completed"], res["tasks"]["total"],
                                                    str(res["aborted"])[:120].replace(",", ";"))
    elif res["tasks"]["completed"] != res["tasks"]["total"] or r.returncode != 0:
        row["status"] = "failed:%d/%d tasks, exit %d" % (res["tasks"]["completed"], res["tasks"]["total"], r.returncode)
    if len(res["failures"]) != failures and row["status"] == "ok":
        row["status"] = "failed:%d of %d failures injected" % (len(res["failures"]), failures)
    row.update(makespan_ticks=res["makespan_ticks"], replans_planner=res["replans"]["planner"],
               replans_agents=res["replans"]["agents"], executions=res["tasks"]["executions"])
    return row


class Progress:
    """A tqdm bar (Debian's python3-tqdm) over the grid, resumed runs counted as done, with the
    failed runs in its postfix."""

    def __init__(self, total, done):
        from tqdm import tqdm
        self.failed = 0
        self.bar = tqdm(total=total, initial=done, unit="run", file=sys.stderr, dynamic_ncols=True,
                        bar_format="{l_bar}{bar}| {n_fmt}/{total_fmt} [{elapsed}<{remaining}, {rate_fmt}] {postfix}")
        self.bar.set_postfix_str("failed 0")

    def step(self, row):
        self.failed += not row["status"].startswith("ok")
        self.bar.set_postfix_str("failed %d" % self.failed, refresh=False)
        self.bar.update(1)

    def close(self):
        self.bar.close()


def hms(s):
    s = int(s)
    return "%d:%02d:%02d" % (s // 3600, s // 60 % 60, s % 60)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--instances", type=int_list, default=[1, 2, 3],
                    help="problem numbers: DIR/problem_<n>.yaml of --missions (default 1,2,3)")
    ap.add_argument("--missions", default=MISSIONS,
                    help="folder of the missions, problem_<n>.yaml (default config/missions; "
                         "benchmarks/missions holds the study's 10 per size)")
    ap.add_argument("--failures", type=int_list, default=[0, 1, 2, 3], help="failure counts (default 0,1,2,3)")
    ap.add_argument("--approaches", default="planner,glocal", help="of planner, glocal, agents, adaptive (default planner,glocal)")
    ap.add_argument("--replan-ticks", default="", help="re-plan costs [ticks] to sweep, e.g. 2,5,10 (default: the config's)")
    ap.add_argument("--failure-kinds", default="full", help="of full, partial, mixed (default full)")
    ap.add_argument("--runs", type=int, default=3, help="runs per setting (default 3; the paper: 30)")
    ap.add_argument("--jobs", type=int, default=1, help="runs at once, each on its own master (default 1)")
    ap.add_argument("--seed", type=int, default=1, help="base seed; every run's seed derives from it (default 1)")
    ap.add_argument("--out", default=os.path.join(ROOT, "results", "quick"), help="output folder")
    ap.add_argument("--timeout", type=int, default=300, help="seconds per run before it is recorded as failed")
    ap.add_argument("--params", default="", help="overlay parameter YAML passed to every run")
    ap.add_argument("--retry-failed", action="store_true", help="run again the runs recorded as failed")
    ap.add_argument("--no-analysis", action="store_true", help="skip the report and figures")
    ap.add_argument("--backend", choices=["ros", "sim"], default="ros",
                    help="ros: every run through roslaunch (default; the committed paper grid); sim: through glocal_sim")
    a = ap.parse_args()
    a.out = os.path.abspath(a.out)  # the nodes run in ~/.ros, not here
    if a.params:
        a.params = os.path.abspath(a.params)
    approaches = [x for x in a.approaches.split(",") if x]
    for x in approaches:
        if x not in APPROACHES:
            ap.error("--approaches: unknown approach '%s' (%s)" % (x, ", ".join(APPROACHES)))
    kinds = [x for x in a.failure_kinds.split(",") if x]
    for x in kinds:
        if x not in FAILURE_KINDS:
            ap.error("--failure-kinds: unknown kind '%s' (%s)" % (x, ", ".join(FAILURE_KINDS)))
    try:
        costs = [str(int(x)) for x in a.replan_ticks.split(",") if x] or [""]
    except ValueError:
        ap.error("--replan-ticks: '%s' is not a list of integers" % a.replan_ticks)
    for x in costs:
        if x and int(x) < 2:
            ap.error("--replan-ticks: %s must be >= 2 (the request tick and the tick the agents stop)" % x)
    a.missions = os.path.abspath(a.missions)
    for i in a.instances:
        if not os.path.exists(os.path.join(a.missions, "problem_%d.yaml" % i)):
            ap.error("--instances: no problem_%d.yaml in %s" % (i, a.missions))
    if a.runs < 1 or a.jobs < 1:
        ap.error("--runs and --jobs must be >= 1")
    if a.params and not os.path.exists(a.params):
        ap.error("--params: no file %s" % a.params)
    if a.backend == "sim" and not os.path.exists(SIM):
        ap.error("--backend sim: no %s (run scripts/setup.sh)" % SIM)

    os.makedirs(os.path.join(a.out, "results"), exist_ok=True)
    csv_path = os.path.join(a.out, "runs.csv")
    done = {}
    old_header = False
    if os.path.exists(csv_path):
        with open(csv_path) as f:
            reader = csv.DictReader(f)
            old_header = reader.fieldnames != COLUMNS
            for row in reader:
                row["replan_ticks"] = row.get("replan_ticks") or ""
                row["failure_kind"] = row.get("failure_kind") or "full"
                done[key(row)] = row
    if old_header:  # a runs.csv from before the replan_ticks and failure_kind columns
        with open(csv_path, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=COLUMNS)
            w.writeheader()
            w.writerows(done.values())
    if a.retry_failed:
        kept = {k: r for k, r in done.items() if r["status"] == "ok"}
        if len(kept) != len(done):
            done = kept
            with open(csv_path, "w", newline="") as f:
                w = csv.DictWriter(f, fieldnames=COLUMNS)
                w.writeheader()
                w.writerows(done.values())
    jobs = [(i, f, ap_, r, rt, k, run_seed(a.seed, i, f, r)) for i in a.instances for f in a.failures
            for r in range(1, a.runs + 1) for rt in costs for k in kinds for ap_ in approaches]
    todo = [j for j in jobs if j[:6] not in done]
    print("benchmark: %d runs in the grid, %d already in %s, %d to run with %d job(s), backend %s" % (
        len(jobs), len(jobs) - len(todo), csv_path, len(todo), a.jobs, a.backend), flush=True)

    new_file = not os.path.exists(csv_path)
    lock = threading.Lock()
    progress = Progress(len(jobs), len(jobs) - len(todo))
    started = time.time()
    with open(csv_path, "a", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=COLUMNS)
        if new_file:
            writer.writeheader()
            f.flush()
        with concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as pool:
            futures = [pool.submit(run_one, j, a.out, a.timeout, a.params, a.backend, a.missions) for j in todo]
            try:
                for fut in concurrent.futures.as_completed(futures):
                    row = fut.result()
                    with lock:
                        writer.writerow(row)
                        f.flush()
                        os.fsync(f.fileno())
                        progress.step(row)
            except KeyboardInterrupt:
                for fut in futures:
                    fut.cancel()
                sys.stderr.write("\ninterrupted: finished runs are in %s; run the same command to resume\n" % csv_path)
                raise
    progress.close()
    print("benchmark: grid done in %s (%d failed runs)" % (hms(time.time() - started), progress.failed))
    if not a.no_analysis:
        # The paper's report compares planner and glocal at one regime; a sweep has its own.
        one_regime = len(costs) == 1 and kinds == ["full"] and set(approaches) <= {"planner", "glocal"}
        script = "analyze.py" if one_regime else "regime_analysis.py"
        subprocess.run(["/usr/bin/python3", os.path.join(HERE, script), a.out], check=True)


if __name__ == "__main__":
    main()
