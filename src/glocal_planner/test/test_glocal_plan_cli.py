#!/usr/bin/env python3
"""End-to-end checks of the glocal_plan CLI: exit codes, summary line, plan file, error messages.

usage: test_glocal_plan_cli.py PATH/TO/glocal_plan CONFIG_DIR PATH/TO/glocal_check
"""
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import yaml

PLAN = sys.argv[1] if len(sys.argv) > 1 else "glocal_plan"
CONFIG = sys.argv[2] if len(sys.argv) > 2 else "config"
CHECK = sys.argv[3] if len(sys.argv) > 3 else "glocal_check"
SMALL = ["--population", "40", "--generations", "200"]

GOOD = """mission: {name: cli, v_max: 2.0}
capabilities: [camera, sonar]
agents:
  - {name: a0, position: [0, 0], capabilities: [camera]}
  - {name: a1, position: [10, 0], capabilities: [camera, sonar]}
tasks:
  - {name: t0, position: [1, 1], capability: camera, duration: 2}
  - {name: t1, position: [9, 3], capability: sonar, duration: 1}
  - {name: t2, position: [4, 4], capability: camera, duration: 0}
"""


def run(*args):
    return subprocess.run([PLAN, *args], capture_output=True, text=True, timeout=120)


class GlocalPlanCli(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.mission = self.write("good.yaml", GOOD)

    def tearDown(self):
        self.dir.cleanup()

    def write(self, name, text):
        path = os.path.join(self.dir.name, name)
        with open(path, "w") as f:
            f.write(text)
        return path

    def test_plans_and_writes_a_valid_plan(self):
        out = os.path.join(self.dir.name, "plan.yaml")
        r = run(self.mission, "-o", out, "--seed", "3", *SMALL)
        self.assertEqual(r.returncode, 0, r.stderr)
        lines = r.stdout.strip().splitlines()
        self.assertEqual(len(lines), 1, r.stdout)
        self.assertIn("makespan", lines[0])
        self.assertIn("wall", lines[0])
        plan = yaml.safe_load(open(out))
        self.assertEqual(plan["mission"], "cli")
        self.assertEqual(plan["planner"]["seed"], 3)
        self.assertEqual(set(plan["assignments"]), {"a0", "a1"})
        tasks = sorted(t for ts in plan["assignments"].values() for t in ts)
        self.assertEqual(tasks, ["t0", "t1", "t2"])
        self.assertNotIn("t1", plan["assignments"]["a0"])  # a0 has no sonar
        self.assertGreater(plan["makespan"], 0)

    def test_same_seed_same_plan(self):
        outs = []
        for i in range(2):
            out = os.path.join(self.dir.name, "p%d.yaml" % i)
            self.assertEqual(run(self.mission, "-o", out, "--seed", "5", *SMALL).returncode, 0)
            plan = yaml.safe_load(open(out))
            outs.append((plan["assignments"], plan["makespan"]))
        self.assertEqual(outs[0], outs[1])

    def test_tsplib_needs_agents(self):
        tsp = self.write("t.tsp", "NAME : t\nEDGE_WEIGHT_TYPE : EUC_2D\nNODE_COORD_SECTION\n1 0 0\n2 1 1\n3 2 0\nEOF\n")
        self.assertEqual(run(tsp, *SMALL).returncode, 2)
        r = run(tsp, "--agents", "2", *SMALL)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("t:", r.stdout)

    def assertBad(self, args, *needles):
        r = run(*args)
        self.assertEqual(r.returncode, 2, (args, r.stdout, r.stderr))
        for needle in needles:
            self.assertIn(needle, r.stderr)
        self.assertNotIn("terminate called", r.stderr)

    def test_bad_missions_exit_2_naming_file_field_value(self):
        cases = [
            ("unknown_cap.yaml", GOOD.replace("capability: sonar", "capability: laser"), "tasks[1].capability", "laser"),
            ("neg.yaml", GOOD.replace("duration: 2", "duration: -2"), "tasks[0].duration", "-2"),
            ("dup.yaml", GOOD.replace("name: a1", "name: a0"), "agents[1].name", "a0"),
            ("nan.yaml", GOOD.replace("[9, 3]", "[.nan, 3]"), "tasks[1].position", "nan"),
            ("type.yaml", GOOD.replace("v_max: 2.0", "v_max: quick"), "mission.v_max", "quick"),
            ("nobody.yaml", GOOD.replace("[camera, sonar]}", "[camera]}"), "tasks[1].capability", "sonar"),
            ("syntax.yaml", "mission: {name: [\n", "(syntax)", "line"),
            ("missing.yaml", GOOD.replace("  - {name: t2, position: [4, 4], capability: camera, duration: 0}\n",
                                          "  - {name: t2, capability: camera, duration: 0}\n"),
             "tasks[2].position", "missing"),
        ]
        for name, text, field, value in cases:
            path = self.write(name, text)
            with self.subTest(name=name):
                self.assertBad([path, *SMALL], path, field, value)

    def test_ectsp_folders(self):
        """An ECTSP instance folder is planned in both modes (benchmarks/ectsp): instance 0 (10
        cities, one salesperson, one pair) to its optimum 79095.49, found by exhaustive search in
        test_ectsp.cpp, with the plan file reporting that objective beside the makespan and the
        pair in order; a malformed table exits 2 naming file, line and text."""
        ectsp = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "benchmarks", "ectsp")
        cities = [line.split() for line in open(os.path.join(ectsp, "instance_0", "Cities_0.txt")).read().splitlines()[1:]]
        pairs = [("city_" + c[0], "city_" + c[5]) for c in cities if c and c[5] != "-1"]
        self.assertEqual(len(pairs), 1)
        for mode, extra in (("enhanced", ["--generations", "300"]), ("paper", [])):
            with self.subTest(mode=mode):
                out = os.path.join(self.dir.name, "ectsp_%s.yaml" % mode)
                r = run(os.path.join(ectsp, "instance_0"), "--mode", mode, "-o", out, *extra)
                self.assertEqual(r.returncode, 0, r.stderr)
                self.assertIn("objective 79095.49", r.stdout)
                plan = yaml.safe_load(open(out))
                self.assertAlmostEqual(plan["objective"], 79095.49, delta=0.01)
                self.assertLess(plan["makespan"], plan["objective"])
                route = plan["assignments"]["salesperson_0"]
                self.assertEqual(len(route), 10)
                self.assertLess(route.index(pairs[0][0]), route.index(pairs[0][1]))
        folder = os.path.join(self.dir.name, "instance_7")
        os.mkdir(folder)
        for name, text in (("Cities_7.txt", "City X Y Duration Color Precede\r\n0 1 2 3 0 -1\r\n1 1 x 3 0 -1\r\n"),
                           ("Depots_7.txt", "destinationDepot X Y\r\n0 0 0\r\n"),
                           ("Salespersons_7.txt", "Salesperson X Y Color Velocity sourceDepot\r\n0 0 0 0 10 0\r\n")):
            self.write(os.path.join("instance_7", name), text)
        self.assertBad([folder, *SMALL], "Cities_7.txt: line 3 = 'x': not a number")

    def test_extended_missions_are_planned(self):
        """Precedence, own speeds, depots and objective weights in a mission YAML are planned by
        both modes: t0 before t2 on one agent, and the objective written beside the makespan."""
        text = (GOOD.replace("duration: 2}", "duration: 2, before: [t2]}").replace("[camera]}", "[camera], speed: 3}")
                .replace("v_max: 2.0}", "v_max: 2.0, objective: {makespan: 1, sum: 0.1}}") + "depots: [[0, 0]]\n")
        path = self.write("extended.yaml", text)
        for mode in ("paper", "enhanced"):
            with self.subTest(mode=mode):
                out = os.path.join(self.dir.name, "extended_%s.yaml" % mode)
                r = run(path, "--mode", mode, "-o", out, *SMALL)
                self.assertEqual(r.returncode, 0, r.stderr)
                plan = yaml.safe_load(open(out))
                self.assertIn("objective", plan)
                owner = [a for a, tasks in plan["assignments"].items() if "t0" in tasks]
                self.assertEqual(len(owner), 1)
                tasks = plan["assignments"][owner[0]]
                self.assertIn("t2", tasks)
                self.assertLess(tasks.index("t0"), tasks.index("t2"))

    def test_the_checker_accepts_extended_missions(self):
        """glocal_check (roslaunch's first step) accepts precedence, own speeds, depots and weights:
        the nodes execute them (docs/design.md §14); a bad extension still exits 2 naming it."""
        text = (GOOD.replace("duration: 2}", "duration: 2, before: [t2]}").replace("[camera]}", "[camera], speed: 3}")
                .replace("v_max: 2.0}", "v_max: 2.0, objective: {makespan: 1, sum: 0.1}}") + "depots: [[0, 0]]\n")
        text = text.replace("name: a0", "name: agent_0").replace("name: a1", "name: agent_1")  # the launch's names
        path = self.write("extended.yaml", text)
        r = subprocess.run([CHECK, path, "--agents", "2", "--config-dir", CONFIG], capture_output=True, text=True)
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        bad = self.write("cycle.yaml", text.replace("duration: 0}", "duration: 0, before: [t0]}"))
        r = subprocess.run([CHECK, bad, "--agents", "2", "--config-dir", CONFIG], capture_output=True, text=True)
        self.assertEqual(r.returncode, 2, r.stdout + r.stderr)
        self.assertIn("precedence cycle", r.stderr)

    def test_bad_arguments_exit_2(self):
        self.assertBad([], "no mission file")
        self.assertBad([os.path.join(self.dir.name, "absent.yaml")], "absent.yaml", "cannot open")
        self.assertBad([self.mission, "--population", "ten"], "--population", "ten")
        self.assertBad([self.mission, "--population", "1"], "population", "'1'")
        self.assertBad([self.mission, "--mode", "quantum"], "mode", "quantum")
        self.assertBad([self.mission, "--frobnicate"], "--frobnicate")
        self.assertBad([self.mission, "--time-limit", "-1"], "time_limit_s")

    def test_bad_config_file_exit_2(self):
        cfg = self.write("planner.yaml", open(os.path.join(CONFIG, "planner.yaml")).read().replace("elitism: 0.05", "elitism: 2"))
        self.assertBad([self.mission, "--config", cfg], cfg, "elitism", "'2'")

    def defaults_copy(self, drop_file, drop_key):
        """config/ copied, with the line setting drop_key removed from drop_file."""
        copy = os.path.join(self.dir.name, "config")
        shutil.copytree(CONFIG, copy, ignore=shutil.ignore_patterns("missions"))
        path = os.path.join(copy, drop_file)
        lines = open(path).read().splitlines(True)
        kept = [x for x in lines if not x.startswith(drop_key + ":")]
        self.assertEqual(len(kept), len(lines) - 1, "%s has no line for %s" % (drop_file, drop_key))
        with open(path, "w") as f:
            f.writelines(kept)
        return copy, path

    def test_glocal_check_accepts_the_committed_defaults(self):
        r = subprocess.run([CHECK, self.mission, "--config-dir", CONFIG], capture_output=True, text=True, timeout=60)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(r.stdout, "cli")

    def test_glocal_check_requires_every_default_key(self):
        for drop_file, drop_key, named in [("system.yaml", "replan_ticks", "replan_ticks"),
                                           ("agent.yaml", "reply_timeout_s", "agent/reply_timeout_s"),
                                           ("environment.yaml", "local_repair_ticks", "environment/local_repair_ticks"),
                                           ("clock.yaml", "max_rate_hz", "clock/max_rate_hz"),
                                           ("planner.yaml", "elitism", "elitism")]:
            with self.subTest(file=drop_file, key=drop_key):
                copy, path = self.defaults_copy(drop_file, drop_key)
                r = subprocess.run([CHECK, self.mission, "--config-dir", copy], capture_output=True, text=True, timeout=60)
                self.assertEqual(r.returncode, 2, r.stdout + r.stderr)
                self.assertIn(path, r.stderr)
                self.assertIn(named, r.stderr)
                shutil.rmtree(copy)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
