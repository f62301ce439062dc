#!/usr/bin/python3
"""glocal_sim and glocal_generate on the command line: --help, a result file, and bad input that
exits 2 with a message naming the file, field or flag and the value.

usage: test_tools_cli.py DEVEL_LIB_DIR MISSIONS_DIR
"""
import os
import subprocess
import sys
import unittest

import yaml

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from temp_files import TempFilesCase  # noqa: E402

LIB = sys.argv[1] if len(sys.argv) > 1 else "devel/lib"
MISSIONS = sys.argv[2] if len(sys.argv) > 2 else "config/missions"
SIM = os.path.join(LIB, "glocal_sim", "glocal_sim")
GENERATE = os.path.join(LIB, "glocal_core", "glocal_generate")
PROBLEM_1 = os.path.join(MISSIONS, "problem_1.yaml")
ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
SCRIPTS = os.path.join(ROOT, "scripts")


def run(*cmd):
    return subprocess.run(list(cmd), capture_output=True, text=True, timeout=120)


class ToolsCli(TempFilesCase):
    def assertBad(self, cmd, *needles):
        r = run(*cmd)
        self.assertEqual(r.returncode, 2, r.stdout + r.stderr)
        for needle in needles:
            self.assertIn(needle, r.stderr)

    def test_help(self):
        for tool in (SIM, GENERATE):
            r = run(tool, "--help")
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("usage:", r.stdout)

    def test_every_command_answers_help(self):
        """Every installed command and every script: --help prints its usage and exits 0, without
        doing anything else (test.sh and setup.sh would otherwise build, benchmark.sh run)."""
        commands = [[os.path.join(LIB, "glocal_planner", b)] for b in ("glocal_plan", "glocal_check", "glocal_fuzz")]
        commands += [[SIM], [GENERATE]]
        for name in sorted(os.listdir(SCRIPTS)):
            path = os.path.join(SCRIPTS, name)
            if name.endswith(".py") and name != "launch_util.py":
                commands.append(["/usr/bin/python3", path])
            elif name.endswith(".sh"):
                commands.append(["bash", path])
        commands.append(["/usr/bin/python3", os.path.join(ROOT, "src", "glocal_viz", "scripts", "record_ready.py")])
        for cmd in commands:
            with self.subTest(command=os.path.basename(cmd[-1])):
                r = run(*cmd, "--help")
                self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
                # The usage names the command (a usage line, or the script's own name in its synopsis).
                self.assertIn(os.path.basename(cmd[-1]).rsplit(".", 1)[0], r.stdout, r.stdout[:300])

    def test_sim_writes_a_complete_result_file(self):
        out = os.path.join(self.dir.name, "r.yaml")
        r = run(SIM, PROBLEM_1, "--approach", "planner", "--failures", "2", "--seed", "4", "-o", out)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("glocal_sim: problem_1: makespan", r.stdout)
        res = yaml.safe_load(open(out))
        self.assertEqual(res["approach"], "planner")
        self.assertEqual(res["tasks"]["completed"], res["tasks"]["total"])
        self.assertEqual(len(res["failures"]), 2)
        self.assertEqual(res["replans"], {"planner": 2, "agents": 0})

    def test_sim_defaults_are_its_usage(self):
        # "Defaults: approach glocal, failures 0, seed 1" (glocal_sim --help): a run naming none.
        out = os.path.join(self.dir.name, "defaults.yaml")
        r = run(SIM, PROBLEM_1, "-o", out)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("approach glocal, failures 0, seed 1", run(SIM, "--help").stdout)
        with open(out) as f:
            res = yaml.safe_load(f)
        self.assertEqual(res["approach"], "glocal")
        self.assertEqual(res["seed"], 1)
        self.assertEqual(res["failures"], [])
        self.assertEqual(res["replans"], {"planner": 0, "agents": 0})

    def test_sim_bad_input(self):
        bad = self.write("bad.yaml", "mission: {name: bad}\ncapabilities: [camera]\nagents:\n"
                                     "  - {name: agent_0, position: [0, 0], capabilities: [camera]}\n"
                                     "tasks:\n  - {name: t0, position: [1, 1], capability: laser, duration: 1}\n")
        self.assertBad([SIM, bad], bad, "tasks[0].capability", "laser")
        self.assertBad([SIM, PROBLEM_1, "--approach", "magic"], "--approach = 'magic'")
        self.assertBad([SIM, PROBLEM_1, "--failures", "10"], "--failures = '10': must be in [0, 9]")
        self.assertBad([SIM, PROBLEM_1, "--seed", "x"], "--seed expects an integer, got 'x'")
        self.assertBad([SIM, PROBLEM_1, "--frobnicate"], "--frobnicate")
        overlay = self.write("o.yaml", "agent: {reply_policy: sometimes}\n")
        self.assertBad([SIM, PROBLEM_1, "--params", overlay], overlay, "agent/reply_policy = 'sometimes'")
        overlay = self.write("p.yaml", "planner: {population: 1}\n")
        self.assertBad([SIM, PROBLEM_1, "--params", overlay], overlay, "population", "'1'")
        self.assertBad([SIM], "no mission file")

    def test_generate_bad_numbers(self):
        self.assertBad([GENERATE, "--tasks", "abc", "-o", "/tmp/x.yaml"], "--tasks expects an integer, got 'abc'")
        self.assertBad([GENERATE, "--tasks", "5", "--area", "wide", "-o", "/tmp/x.yaml"], "--area expects a number, got 'wide'")


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
