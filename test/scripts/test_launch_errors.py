#!/usr/bin/python3
"""Bad input ends roslaunch with a non-zero exit and a message naming the file, field and value."""
import os
import subprocess
import sys
import unittest

# The tools' launcher (scripts/launch_util.py): one implementation for tools and tests.
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
from launch_util import roslaunch  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from temp_files import TempFilesCase  # noqa: E402

LAUNCH = sys.argv[1] if len(sys.argv) > 1 else "launch/benchmark.launch"

BAD_MISSION = """mission: {name: bad}
capabilities: [camera]
agents:
  - {name: agent_0, position: [0, 0], capabilities: [camera]}
tasks:
  - {name: t0, position: [1, 1], capability: laser, duration: 1}
"""


class LaunchRejectsBadInput(TempFilesCase):
    def assertRejected(self, args, *needles):
        r = roslaunch(LAUNCH, args, timeout=60)
        out = r.stdout + r.stderr
        self.assertNotEqual(r.returncode, 0, out[-2000:])
        for needle in needles:
            self.assertIn(needle, out)
        self.assertNotIn("process[environment", out, "nodes were started despite the bad input")
        # The check's line is the last word: roslaunch is stopped before its RLException dump.
        self.assertIn("the launch stops here; no node was started", out)
        self.assertNotIn("RLException", out)

    # roslaunch itself ignores an argument the file does not declare; the launch's first check does not.
    def test_a_misspelled_argument_names_the_nearest_one(self):
        self.assertRejected(["mission:=problem_1", "approch:=planner"], "unknown argument 'approch'",
                            "did you mean 'approach'?")

    def test_a_misspelled_argument_through_the_package(self):
        r = roslaunch(["glocal_bringup", "benchmark.launch"], ["mission:=problem_1", "failurs:=2"], timeout=60)
        self.assertNotEqual(r.returncode, 0, r.stdout[-2000:])
        self.assertIn("unknown argument 'failurs' (did you mean 'failures'?)", r.stdout)
        self.assertNotIn("process[environment", r.stdout)
        self.assertNotIn("RLException", r.stdout)

    def test_run_sh_refuses_a_misspelled_argument_before_building_anything(self):
        run_sh = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts", "run.sh")
        r = subprocess.run([run_sh, "approch:=planner"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                           timeout=30)
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn("unknown argument 'approch' (did you mean 'approach'?)", r.stderr)
        self.assertNotIn("setup:", r.stdout + r.stderr)  # refused before the set-up check

    def test_a_bad_time_mode_or_scale(self):
        self.assertRejected(["mission:=problem_1", "time:=sidereal"], "launch arg time = 'sidereal': must be lockstep | wall")
        self.assertRejected(["mission:=problem_1", "time:=wall", "time_scale:=-2"],
                            "launch arg time_scale = '-2': must be a number > 0")

    def test_unknown_capability(self):
        path = self.write("bad.yaml", BAD_MISSION)
        self.assertRejected(["mission:=" + path, "agents:=1"], path, "tasks[0].capability", "laser")

    def test_missing_mission_file(self):
        self.assertRejected(["mission:=/nonexistent/m.yaml"], "/nonexistent/m.yaml", "cannot open")

    def test_agent_count_mismatch(self):
        self.assertRejected(["mission:=problem_1", "agents:=4"], "agents = '4'", "has 10 agents")

    def test_failures_out_of_range(self):
        self.assertRejected(["mission:=problem_1", "failures:=10"], "failures = '10'")

    def test_bad_approach(self):
        self.assertRejected(["mission:=problem_1", "approach:=magic"], "approach = 'magic'")

    def test_bad_overlay_parameter(self):
        overlay = self.write("overlay.yaml", "planner:\n  population: 1\n")
        self.assertRejected(["mission:=problem_1", "params:=" + overlay], overlay, "population", "'1'")

    def test_bad_run_wide_parameter_in_overlay(self):
        overlay = self.write("tick.yaml", "tick_s: -1\n")
        self.assertRejected(["mission:=problem_1", "params:=" + overlay], "tick_s = '-1.0'", "must be > 0")

    def test_bad_agent_parameter_in_overlay(self):
        overlay = self.write("policy.yaml", "agent: {reply_policy: sometimes}\n")
        self.assertRejected(["mission:=problem_1", "params:=" + overlay], "agent/reply_policy = 'sometimes'")

    def test_bad_environment_parameter_in_overlay(self):
        overlay = self.write("window.yaml", "environment: {failure_window_high: 0.1}\n")
        self.assertRejected(["mission:=problem_1", "params:=" + overlay], "environment/failure_window_high = '0.1'")

    def test_lookahead_with_a_time_limited_planner(self):
        # The agents would run the planner's GA to predict it: a time-limited search differs per agent.
        overlay = self.write("lookahead.yaml", "agent: {replan_strategy: lookahead}\nplanner: {time_limit_s: 0.5}\n")
        self.assertRejected(["mission:=problem_1", "approach:=adaptive", "params:=" + overlay],
                            "planner/time_limit_s = '0.5'", "agent/replan_strategy lookahead")

    def test_unknown_parameter_in_overlay(self):
        overlay = self.write("typo.yaml", "environment: {stall_timeout: 5}\n")
        self.assertRejected(["mission:=problem_1", "params:=" + overlay], overlay, "environment/stall_timeout")

    # machines:= (docs/scale.md, "Several machines": the file is checked before any node starts.
    def test_machines_file_with_an_unknown_agent(self):
        machines = self.write("m.yaml", "machines:\n  - {name: field, address: 10.0.0.2, agents: [agent_3, agent_12]}\n")
        self.assertRejected(["mission:=problem_1", "machines:=" + machines], machines, "machines[0].agents", "'agent_12'")

    def test_machines_file_placing_an_agent_twice(self):
        machines = self.write("twice.yaml", "machines:\n  - {name: a, address: h1, agents: [agent_1]}\n"
                                            "  - {name: b, address: h2, agents: [agent_1]}\n")
        self.assertRejected(["mission:=problem_1", "machines:=" + machines], "machines[1].agents",
                            "'agent_1' already runs on machine 'a'")

    def test_machines_file_with_a_bad_port(self):
        machines = self.write("port.yaml", "machines:\n  - {name: field, address: h, ssh_port: 0, agents: []}\n")
        self.assertRejected(["mission:=problem_1", "machines:=" + machines], "machines[0].ssh_port", "0")

    def test_missing_machines_file(self):
        self.assertRejected(["mission:=problem_1", "machines:=/nonexistent/machines.yaml"],
                            "/nonexistent/machines.yaml", "cannot read")


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
