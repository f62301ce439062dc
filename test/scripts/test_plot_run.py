#!/usr/bin/python3
"""scripts/plot_run.py on a small committed run (test/runs/: the fallback mission, approach
glocal, seed 3, test/params/fallback.yaml: one failure, repaired by the planner).

The oracles: the mission's geometry (travel = distance / v_max, work = the task's duration; tick
k is the simulated second [k, k + 1)), the result file read by hand, and the bag of the same run,
whose timeline is rebuilt from the world states alone and must equal the result file's.

usage: test_plot_run.py
"""
import math
import os
import subprocess
import sys
import tempfile
import unittest

import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))
PLOT = os.path.join(ROOT, "scripts", "plot_run.py")
RUNS = os.path.join(ROOT, "test", "runs")
RESULT = os.path.join(RUNS, "fallback_result.yaml")
BAG = os.path.join(RUNS, "fallback.bag")
MISSION = os.path.join(ROOT, "test", "missions", "fallback.yaml")


def plot(*args):
    return subprocess.run(["/usr/bin/python3", PLOT] + list(args), capture_output=True, text=True, timeout=120)


def timeline(path):
    r = plot(path, "--print")
    if r.returncode != 0:
        raise AssertionError(r.stderr)
    return r.stdout.splitlines()


class PlotRun(unittest.TestCase):
    def test_segments_follow_the_missions_geometry(self):
        with open(MISSION) as f:
            m = yaml.safe_load(f)
        v = m["mission"]["v_max"]
        start = {a["name"]: a["position"] for a in m["agents"]}
        task = {t["name"]: t for t in m["tasks"]}
        lines = set(timeline(RESULT))
        # agent_1 (before it fails at tick 42): task_5 from its start, then task_4.
        t = 0.0
        where = start["agent_1"]
        for name in ("task_5", "task_4"):
            travel_start = math.floor(t)
            arrive = t + math.dist(where, task[name]["position"]) / v
            done = arrive + task[name]["duration"]
            self.assertIn("agent_1 travel %d %d %s" % (travel_start, math.floor(arrive), name), lines)
            self.assertIn("agent_1 work %d %d %s" % (math.floor(arrive), math.floor(done) + 1, name), lines)
            t, where = done, task[name]["position"]
        # agent_0's first task, task_12: 10.77 s of travel, 10 s of work.
        arrive = math.dist(start["agent_0"], task["task_12"]["position"]) / v
        self.assertIn("agent_0 travel 0 %d task_12" % math.floor(arrive), lines)
        self.assertIn("agent_0 work %d %d task_12" % (math.floor(arrive), math.floor(arrive + 10.0) + 1), lines)

    def test_failure_repairs_and_replan_as_in_the_result_file(self):
        lines = timeline(RESULT)
        # By hand from test/runs/fallback_result.yaml: agent_1 fails at tick 42, its six tasks all go
        # to agent_0 (the other sonar agent), through the re-plan requested at 42, in effect at 47.
        self.assertEqual(lines[0], "mission fallback approach glocal makespan 297")
        self.assertIn("failure agent_1 42 injected full", lines)
        repaired = sorted(l for l in lines if l.startswith("repaired "))
        self.assertEqual(repaired, ["repaired %s agent_1 -> agent_0" % t for t in
                                    sorted(["task_13", "task_2", "task_7", "task_11", "task_10", "task_14"])])
        self.assertIn("replan 42 47", lines)
        self.assertEqual(len([l for l in lines if " work " in l]), 16)  # one per task

    def test_bag_gives_the_result_files_timeline(self):
        from_bag, from_result = timeline(BAG), timeline(RESULT)
        # The bag does not say the approach; everything else must agree.
        self.assertEqual(from_bag[0], "mission fallback approach  makespan 297")
        self.assertEqual(from_bag[1:], from_result[1:])

    def test_figure_is_written_from_either(self):
        with tempfile.TemporaryDirectory() as d:
            for src in (RESULT, BAG):
                out = os.path.join(d, os.path.basename(src) + ".png")
                r = plot(src, "-o", out)
                self.assertEqual(r.returncode, 0, r.stderr)
                with open(out, "rb") as f:
                    self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
                self.assertGreater(os.path.getsize(out), 20000)  # a drawn chart, not an empty canvas

    def test_bad_input_names_the_file_and_exits_2(self):
        with tempfile.TemporaryDirectory() as d:
            old = os.path.join(d, "old.yaml")
            with open(RESULT) as f:
                doc = yaml.safe_load(f)
            for c in doc["completions"].values():
                del c["travel_start_tick"]
            with open(old, "w") as f:
                yaml.safe_dump(doc, f)
            mission = os.path.join(d, "mission.yaml")
            with open(MISSION) as f, open(mission, "w") as g:
                g.write(f.read())
            for path, needle in ((os.path.join(d, "none.yaml"), "no such file"), (old, "travel_start_tick"),
                                 (mission, "not a result file")):
                r = plot(path, "--print")
                self.assertEqual(r.returncode, 2, r.stderr)
                self.assertIn(path, r.stderr)
                self.assertIn(needle, r.stderr)
        r = plot(RESULT)
        self.assertEqual(r.returncode, 2)  # nothing to do: argparse's usage error
        self.assertIn("-o FILE", r.stderr)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
