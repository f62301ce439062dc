#!/usr/bin/python3
"""An agent that hangs inside the failure notification freezes neither the environment nor its
stall watchdog.

Two fake agents (processes of this script) never answer notify_failure, as a robot that hangs
(SIGSTOP) would. With a failure due at tick 0 (eq. 5 window 0..0) the environment's call to the
victim blocks forever. While it does, the environment must still answer lock_task (its
notifications run on a thread of their own), and the watchdog (on its own queue and thread) must
end the run after stall_timeout_s with exit 3.

usage: test_environment_watchdog.py DEVEL_LIB_DIR CONFIG_DIR MISSION.yaml
"""
import os
import shutil
import subprocess
import sys
import tempfile
import threading
import time
import unittest
import uuid

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "scripts"))
sys.path.insert(0, HERE)


def fake_agent(name, mission_path, marker_dir):
    """A participant that reports tick 0 and then hangs in notify_failure."""
    import rospy
    import yaml
    from glocal_msgs.msg import AgentState, Heartbeat, Plan, TickReport, WorldUpdate
    from glocal_msgs.srv import NotifyFailure

    rospy.init_node(name + "_node")  # agent `name`'s node: the environment takes its state only from it
    mission = yaml.safe_load(open(mission_path))
    me = next(a for a in mission["agents"] if a["name"] == name)
    tasks = [t["name"] for t in mission["tasks"]]
    def hang(req):
        open(os.path.join(marker_dir, "notified_" + name), "w").close()
        time.sleep(3600)

    rospy.Service(name + "/notify_failure", NotifyFailure, hang)
    states = rospy.Publisher("agent_state", AgentState, queue_size=10)
    rospy.Publisher("plan", Plan, queue_size=1, latch=True)  # the environment waits for a plan publisher
    rospy.Subscriber("world_update", WorldUpdate, lambda msg: None)  # what a real agent reads
    rospy.Subscriber("tick_report", TickReport, lambda msg: None)
    # Heartbeats and the liveness link, as a real agent has them: the environment is ready (every
    # node connected) only with both.
    rospy.Subscriber(name + "/liveness", Heartbeat, lambda msg: None)
    beats = rospy.Publisher("heartbeat", Heartbeat, queue_size=10)
    while not rospy.is_shutdown():  # until the environment is gone (wall time: no /clock here)
        beats.publish(Heartbeat(agent=name))
        states.publish(AgentState(agent=name, tick=0, x=me["position"][0], y=me["position"][1],
                                  state=AgentState.EXECUTE, current_task=tasks[0], allocated_tasks=tasks))
        time.sleep(0.2)


def lock_answered(env, ns, timeout_s=3.0):
    """True when the environment answers one lock_task call within timeout_s (wall seconds)."""
    os.environ.update({k: env[k] for k in ("ROS_MASTER_URI", "ROS_IP")})
    import rospy
    from glocal_msgs.srv import LockTask
    rospy.init_node("watchdog_tester", anonymous=True, disable_signals=True)
    answer = []
    # In agent_0's name, as agent_0's node calls it (the environment checks the caller).
    proxy = rospy.ServiceProxy(ns + "/lock_task", LockTask, headers={"callerid": ns + "/agent_0_node"})

    def call():
        try:
            answer.append(proxy(agent="agent_0", task="task_0", acquire=True).granted)
        except Exception as e:  # noqa: BLE001 - any failure counts as no answer
            answer.append(e)
    caller = threading.Thread(target=call, daemon=True)
    caller.start()
    caller.join(timeout_s)
    return bool(answer) and answer[0] is True


class WatchdogOnItsOwnThread(unittest.TestCase):
    def test_hung_notification_does_not_stop_the_watchdog(self):
        from test_node_params import NodeParameters, defaults  # the node-test harness (own master)
        NodeParameters.setUpClass()
        try:
            env = NodeParameters.env
            ns = "/hang"
            params = defaults()
            params.update({"environment/failures": 1, "environment/failure_window_low": 0.0,
                           "environment/failure_window_high": 0.0, "environment/stall_timeout_s": 5.0,
                           # the hung fake still beats (its main thread does): nobody is found hung;
                           # this test is about the stall watchdog
                           "environment/agent_timeout_s": 600.0})
            markers = tempfile.mkdtemp(prefix="glocal_watchdog_")
            result = os.path.join(markers, "result.yaml")
            params["environment/result_file"] = result  # a stall keeps what was finished, and why
            for key, value in params.items():
                NodeParameters.proxy.setParam("/test", ns + "/" + key, value)
            fakes = [subprocess.Popen([sys.executable, __file__, "--fake", name, MISSION, markers, "__ns:=" + ns], env=env,
                                      stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
                     for name in ("agent_0", "agent_1")]
            started = time.time()
            node = subprocess.Popen([os.path.join(LIB, "glocal_environment", "environment_node"), "__ns:=" + ns,
                                     "__name:=environment"], env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                    text=True)
            try:
                deadline = time.time() + 30
                while not any(f.startswith("notified_") for f in os.listdir(markers)) and time.time() < deadline:
                    time.sleep(0.05)  # waiting for the environment to reach the hung agent (test set-up only)
                self.assertTrue(os.listdir(markers), "the environment never called notify_failure")
                self.assertTrue(lock_answered(env, ns), "lock_task unanswered while an agent hangs in notify_failure")
                out, _ = node.communicate(timeout=60)
                code = node.returncode
                with open(result) as f:
                    recorded = f.read()
            finally:
                if node.poll() is None:
                    node.kill()
                    node.wait()
                for p in fakes:
                    p.kill()
                    p.wait()
                shutil.rmtree(markers, ignore_errors=True)
            self.assertIn("fails at tick 0", out, "no failure was injected: the test did not reach the hang")
            self.assertIn("every node connected", out, "the environment never saw the fakes' links")
            self.assertEqual(code, 3, out)
            self.assertIn("no progress for", out)
            self.assertIn("\naborted: stalled at tick ", recorded)
            self.assertIn("waiting for agent_", recorded)
            self.assertLess(time.time() - started, 30, "the watchdog took far longer than stall_timeout_s")
        finally:
            NodeParameters.tearDownClass()


if __name__ == "__main__":
    if len(sys.argv) > 1 and sys.argv[1] == "--fake":
        fake_agent(sys.argv[2], sys.argv[3], sys.argv[4])
        sys.exit(0)
    LIB = sys.argv[1] if len(sys.argv) > 1 else "devel/lib"
    CONFIG = sys.argv[2] if len(sys.argv) > 2 else "config"
    MISSION = os.path.abspath(sys.argv[3] if len(sys.argv) > 3 else "test/missions/two_agents.yaml")
    # The harness module reads its paths from argv too.
    sys.argv = [sys.argv[0], LIB, CONFIG, MISSION]
    unittest.main(argv=sys.argv[:1], verbosity=2, warnings=False)  # see test_faults.py
