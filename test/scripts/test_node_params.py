#!/usr/bin/python3
"""Every node fails loudly on a missing or invalid parameter: a FATAL line naming the fully
resolved parameter (and its value), exit 2 — and the environment's stall watchdog ends a run
that makes no progress with exit 3.

glocal_check rejects bad input before roslaunch starts a node, so this path is only reachable by
starting a node by hand, as a user does with rosrun: each case starts one node binary against a
private master, under a namespace of its own, with the committed defaults plus one change.

usage: test_node_params.py DEVEL_LIB_DIR CONFIG_DIR MISSION.yaml
"""
import os
import socket
import subprocess
import sys
import time
import unittest
import uuid
import xmlrpc.client

import yaml

LIB = sys.argv[1] if len(sys.argv) > 1 else "devel/lib"
CONFIG = sys.argv[2] if len(sys.argv) > 2 else "config"
MISSION = sys.argv[3] if len(sys.argv) > 3 else "test/missions/two_agents.yaml"
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
from launch_util import free_port, kill_run  # noqa: E402

NODES = {
    "planner": ("glocal_planner", "planner_node", "planner"),
    "clock": ("glocal_clock", "clock_node", "clock"),
    "environment": ("glocal_environment", "environment_node", "environment"),
    "agent": ("glocal_agent", "agent_node", "agent_0_node"),
}


def defaults():
    """The parameters benchmark.launch sets, relative to the run namespace."""
    p = {}
    for name, ns in (("system", ""), ("agent", "agent/"), ("environment", "environment/"), ("clock", "clock/"),
                     ("planner", "planner/")):
        for key, value in (yaml.safe_load(open(os.path.join(CONFIG, name + ".yaml"))) or {}).items():
            p[ns + key] = value
    p.update({"mission_file": os.path.abspath(MISSION), "approach": "glocal", "seed": 1,
              "environment/result_file": "", "agent_0_node/agent": "agent_0"})
    return p


class NodeParameters(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.run_id = uuid.uuid4().hex
        cls.port = free_port()
        cls.uri = "http://127.0.0.1:%d" % cls.port
        cls.env = dict(os.environ, ROS_MASTER_URI=cls.uri, GLOCAL_RUN_ID=cls.run_id, ROS_IP="127.0.0.1")
        cls.env["PATH"] = "/usr/bin:" + cls.env.get("PATH", "")
        cls.env.pop("ROS_HOSTNAME", None)
        cls.master = subprocess.Popen(["rosmaster", "--core", "-p", str(cls.port)], env=cls.env,
                                      stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
        cls.proxy = xmlrpc.client.ServerProxy(cls.uri)
        deadline = time.time() + 30
        while True:
            try:
                cls.proxy.getSystemState("/test")
                break
            except (ConnectionRefusedError, OSError, socket.error):
                if time.time() > deadline:
                    raise
                time.sleep(0.1)
        cls.case = 0

    @classmethod
    def tearDownClass(cls):
        cls.master.terminate()
        cls.master.wait(timeout=10)
        kill_run(cls.run_id)  # anything a case left behind

    def start(self, node, change=None, drop=None, timeout=30):
        """Runs `node` with the defaults, `change` (dict) applied and `drop` (key) removed."""
        NodeParameters.case += 1
        ns = "/case%d" % NodeParameters.case
        params = defaults()
        params.update(change or {})
        if drop:
            del params[drop]
        for key, value in params.items():
            self.proxy.setParam("/test", ns + "/" + key, value)
        pkg, binary, name = NODES[node]
        cmd = [os.path.join(LIB, pkg, binary), "__ns:=" + ns, "__name:=" + name]
        r = subprocess.run(cmd, env=self.env, capture_output=True, text=True, timeout=timeout)
        return ns, r.returncode, r.stdout + r.stderr

    def assertFatal(self, node, needles, change=None, drop=None):
        ns, code, out = self.start(node, change, drop)
        self.assertEqual(code, 2, out)
        self.assertIn("FATAL", out)
        for needle in needles:
            self.assertIn(needle.replace("NS", ns), out)

    def test_missing_parameter_of_each_node(self):
        for node, key in [("environment", "environment/local_repair_ticks"), ("clock", "clock/max_rate_hz"),
                          ("agent", "agent/reply_timeout_s"), ("planner", "planner/population"),
                          ("environment", "replan_ticks"), ("agent", "mission_file")]:
            with self.subTest(node=node, key=key):
                self.assertFatal(node, ["param NS/%s: required parameter is missing" % key], drop=key)

    def test_invalid_value_of_each_node(self):
        cases = [
            ("environment", {"environment/stall_timeout_s": -1.0}, "NS/environment/stall_timeout_s = '-1.0'"),
            ("environment", {"environment/failures": 2}, "NS/environment/failures = '2'"),
            ("clock", {"clock/max_rate_hz": -5.0}, "NS/clock/max_rate_hz = '-5.0'"),
            ("clock", {"tick_s": 0.0}, "NS/tick_s = '0.0'"),
            ("agent", {"agent/reply_policy": "sometimes"}, "NS/agent/reply_policy = 'sometimes'"),
            ("agent", {"agent_0_node/agent": "agent_9"}, "agent_9"),
            ("agent", {"replan_model": "psychic"}, "NS/replan_model = 'psychic'"),
            ("planner", {"planner/population": 1}, "population"),
        ]
        for node, change, needle in cases:
            with self.subTest(node=node, change=change):
                self.assertFatal(node, [needle], change=change)

    def test_wrongly_typed_value(self):
        self.assertFatal("environment", ["param NS/replan_ticks: must be an integer"], change={"replan_ticks": "five"})

    def test_stall_watchdog_ends_a_run_without_progress(self):
        # Nobody else is there: the environment never gets its agents, so after stall_timeout_s
        # it gives up with exit 3 and says what it was waiting for.
        started = time.time()
        ns, code, out = self.start("environment", {"environment/stall_timeout_s": 2.0}, timeout=60)
        self.assertEqual(code, 3, out)
        self.assertIn("no progress for 2 s", out)
        self.assertIn("not all nodes connected", out)
        self.assertGreaterEqual(time.time() - started, 2.0)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
