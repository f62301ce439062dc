#!/usr/bin/python3
"""The stall watchdog still ends a run when an agent hangs inside the failure notification.

The environment tells agents of a failure by service calls from its main spinner. Here two fake
agents (processes of this script) answer nothing: their notify_failure handlers never return,
as a robot that hangs (SIGSTOP) would. With a failure due at tick 0 (eq. 5 window 0..0) the
environment's call to the victim blocks forever; the watchdog, on a thread and queue of its
own, must still end the run after stall_timeout_s with exit 3.

usage: test_environment_watchdog.py DEVEL_LIB_DIR CONFIG_DIR MISSION.yaml
"""
import os
import subprocess
import sys
import time
import unittest
import uuid

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "scripts"))
sys.path.insert(0, HERE)


def fake_agent(name, mission_path):
    """A participant that reports tick 0 and then hangs in notify_failure."""
    import rospy
    import yaml
    from glocal_msgs.msg import AgentState, Plan, TickReport, WorldState
    from glocal_msgs.srv import NotifyFailure

    rospy.init_node(name + "_fake")
    mission = yaml.safe_load(open(mission_path))
    me = next(a for a in mission["agents"] if a["name"] == name)
    tasks = [t["name"] for t in mission["tasks"]]
    rospy.Service(name + "/notify_failure", NotifyFailure, lambda req: time.sleep(3600))
    states = rospy.Publisher("agent_state", AgentState, queue_size=10)
    rospy.Publisher("plan", Plan, queue_size=1, latch=True)  # the environment waits for a plan publisher
    rospy.Subscriber("world_state", WorldState, lambda msg: None)
    rospy.Subscriber("tick_report", TickReport, lambda msg: None)
    while not rospy.is_shutdown():  # until the environment is gone (wall time: no /clock here)
        states.publish(AgentState(agent=name, tick=0, x=me["position"][0], y=me["position"][1],
                                  state=AgentState.EXECUTE, current_task=tasks[0], allocated_tasks=tasks))
        time.sleep(0.2)


class WatchdogOnItsOwnThread(unittest.TestCase):
    def test_hung_notification_does_not_stop_the_watchdog(self):
        from test_node_params import NodeParameters, defaults  # the node-test harness (own master)
        NodeParameters.setUpClass()
        try:
            env = NodeParameters.env
            ns = "/hang"
            params = defaults()
            params.update({"environment/failures": 1, "environment/failure_window_low": 0.0,
                           "environment/failure_window_high": 0.0, "environment/stall_timeout_s": 2.0,
                           "use_sim_time": False})
            for key, value in params.items():
                NodeParameters.proxy.setParam("/test", ns + "/" + key, value)
            fakes = [subprocess.Popen([sys.executable, __file__, "--fake", name, MISSION, "__ns:=" + ns], env=env,
                                      stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
                     for name in ("agent_0", "agent_1")]
            started = time.time()
            try:
                r = subprocess.run([os.path.join(LIB, "glocal_environment", "environment_node"), "__ns:=" + ns,
                                    "__name:=environment"], env=env, capture_output=True, text=True, timeout=60)
            finally:
                for p in fakes:
                    p.kill()
                    p.wait()
            out = r.stdout + r.stderr
            self.assertIn("fails at tick 0", out, "no failure was injected: the test did not reach the hang")
            self.assertEqual(r.returncode, 3, out)
            self.assertIn("no progress for", out)
            self.assertLess(time.time() - started, 30, "the watchdog took far longer than stall_timeout_s")
        finally:
            NodeParameters.tearDownClass()


if __name__ == "__main__":
    if len(sys.argv) > 1 and sys.argv[1] == "--fake":
        fake_agent(sys.argv[2], sys.argv[3])
        sys.exit(0)
    LIB = sys.argv[1] if len(sys.argv) > 1 else "devel/lib"
    CONFIG = sys.argv[2] if len(sys.argv) > 2 else "config"
    MISSION = os.path.abspath(sys.argv[3] if len(sys.argv) > 3 else "test/missions/two_agents.yaml")
    # The harness module reads its paths from argv too.
    sys.argv = [sys.argv[0], LIB, CONFIG, MISSION]
    unittest.main(argv=sys.argv[:1], verbosity=2)
