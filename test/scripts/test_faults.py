#!/usr/bin/python3
"""Fault-injection suite (docs/faults.md: real faults in a whole roslaunch run, judged from the
result file.

One case per call (each needs its own ROS master and rospy can join only one per process):

    test_faults.py LAUNCH CASE [GLOCAL_SIM]   run one case (a unittest)
    test_faults.py --list           the case names

The test joins the run's master as a listener, and at the moment its case names — a tick, the
first help request, the first task allocation, the first world state with a re-plan pending —
sends SIGKILL or SIGSTOP to processes of this run only (found by the run's GLOCAL_RUN_ID tag and
the node's __name). The run must then end by itself (roslaunch exit 0) with a result in which
every task is completed, no completion is credited to a dead agent at or after the tick it was
detected in, every fault is recorded with its cause, and every injected failure happened too.
It prints how long detection took (kill to the environment's log line, wall seconds).

The message-loss cases signal nobody: every node drops the given fraction of the lossy topics'
messages. The protocol sends again what goes unanswered, so the result file must be the one
glocal_sim computes without any loss (deterministic model, every reply awaited).
"""
import os
import re
import signal
import subprocess
import sys
import tempfile
import threading
import time
import unittest

import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "scripts"))
from launch_util import Launch  # noqa: E402

TIMEOUT_S = 240
# Paced so a listener can act inside a tick (50 ticks per wall second); the hang timeout is the
# default (config/environment.yaml); a run that stalls anyway fails after 20 s, not 60.
PARAMS = "clock: {max_rate_hz: 50.0}\nenvironment: {stall_timeout_s: 20.0}\n"

KILL, STOP = signal.SIGKILL, signal.SIGSTOP
ENDINGS = ("roslaunch", "mission_end")  # whom: cases whose mission cannot complete
INFRASTRUCTURE = ("relay", "clock", "environment")  # whom: respawned nodes; the result must be the undisturbed run's
# name: approach, injected failures, trigger, whom, signal.
#   trigger: ("tick", N) | "help_request" | "allocation" | "replan_pending" | "environment_ready"
#            | "failure_notice" (the environment's `failure` message, sent just before it calls each
#            agent's notify_failure: a kill then lands in the middle of the notice round)
#            (the environment's READY: every node connected, tick 0 not yet there)
#   whom: "busiest" (the live agent with most tasks) | "two_busiest" | "requester" | "other_helper"
#         | "winner" | "planner" | "relay" | "clock" | an agent's name
CASES = {
    "agent_crash_mid_route_glocal": ("glocal", 0, ("tick", 40), "busiest", KILL),
    "agent_crash_mid_route_planner": ("planner", 0, ("tick", 40), "busiest", KILL),
    "agent_hang_glocal": ("glocal", 0, ("tick", 40), "busiest", STOP),
    "agent_hang_planner": ("planner", 0, ("tick", 40), "busiest", STOP),
    "negotiator_crash_mid_negotiation": ("glocal", 1, "help_request", "requester", KILL),  # STOP, then KILL
    "helper_crash_before_reply": ("glocal", 1, "help_request", "other_helper", KILL),
    "helper_crash_after_assignment": ("glocal", 1, "allocation", "winner", KILL),
    "planner_crash_before_replan": ("planner", 1, ("tick", 20), "planner", KILL),
    "planner_crash_during_replan": ("planner", 1, "replan_pending", "planner", KILL),
    "agent_crash_before_tick_zero": ("glocal", 0, "environment_ready", "agent_3", KILL),
    "two_crashes_at_once_glocal": ("glocal", 0, ("tick", 40), "two_busiest", KILL),
    "two_crashes_at_once_planner": ("planner", 0, ("tick", 40), "two_busiest", KILL),
    "crash_on_top_of_injected_glocal": ("glocal", 2, ("tick", 60), "busiest", KILL),
    "crash_on_top_of_injected_planner": ("planner", 2, ("tick", 60), "busiest", KILL),
    # Infrastructure that respawns: the relay (stateless), the clock (it resumes at the current
    # tick) and the environment; the result is glocal_sim's, as if nothing had happened.
    "relay_crash_mid_route": ("glocal", 1, ("tick", 30), "relay", KILL),
    "relay_crash_during_negotiation": ("glocal", 1, "help_request", "relay", KILL),
    "clock_crash_mid_route": ("glocal", 1, ("tick", 30), "clock", KILL),
    "clock_crash_during_negotiation": ("glocal", 1, "help_request", "clock", KILL),
    "clock_crash_during_replan": ("planner", 1, "replan_pending", "clock", KILL),
    # The environment respawns and replays its journal (every input it took, in order).
    "environment_crash_mid_route": ("glocal", 1, ("tick", 30), "environment", KILL),
    "environment_crash_during_negotiation": ("glocal", 1, "help_request", "environment", KILL),
    "environment_crash_during_replan": ("planner", 1, "replan_pending", "environment", KILL),
    "environment_crash_during_notices": ("glocal", 1, "failure_notice", "environment", KILL),
    # Endings that cannot complete: the result keeps what was finished and names the cause; the
    # agents roslaunch then stops are not recorded as crashes.
    "launch_interrupted_ends_truthfully": ("planner", 1, ("tick", 30), "roslaunch", signal.SIGINT),
    # The required node dies: the launch ends, and the result says so.
    "mission_end_crash_ends_truthfully": ("glocal", 1, ("tick", 30), "mission_end", KILL),
    "message_loss_5_percent_glocal": ("glocal", 2, None, 0.05, None),
    "message_loss_10_percent_planner": ("planner", 2, None, 0.10, None),
}


class Saboteur:
    """Listens to one run and sends the case's signal at the case's moment (in a callback)."""

    def __init__(self, launch, trigger, whom, sig):
        self.launch, self.trigger, self.whom, self.sig = launch, trigger, whom, sig
        self.lock = threading.Lock()
        self.tick = 0
        self.world = None
        self.failed = set()  # agents the environment has announced broken
        self.allocations = set()  # request ids with a published outcome
        self.done = False
        self.victims = []  # node names signalled
        self.kill_tick = None
        self.kill_wall = None
        self.planner_pid_before = None
        self.note = ""
        self.open_at_death = None  # requester case: its watched request had no outcome yet
        self.sigkill_wall = None   # requester case: the SIGKILL after the SIGSTOP
        self.agent_pids = {}       # node -> pid, read at the first tick (finding one scans /proc)
        self.regressions = []      # (latest world tick seen, older tick published after it)
        self.latched_heard = set()  # environment case: agents whose latched state a late joiner got
        self.latched_expected = None  # the live agents then

    def start(self):
        os.environ.update({k: self.launch.env[k] for k in ("ROS_MASTER_URI", "ROS_IP")})
        import rospy
        from glocal_msgs.msg import FailureNotice, HelpRequest, MissionResult, TaskAllocation, Tick, TickReport, WorldState
        rospy.init_node("fault_saboteur", anonymous=True, disable_signals=True)
        rospy.Subscriber("tick", Tick, self.on_tick, queue_size=10, tcp_nodelay=True)
        rospy.Subscriber("world_state", WorldState, self.on_world, queue_size=10, tcp_nodelay=True)
        # Help requests as their requester sends them (to the relay): one hop, not two, so a
        # requester is frozen before its round, which needs four hops, can be over.
        rospy.Subscriber("to_relay/help_request", HelpRequest, self.on_help, queue_size=100, tcp_nodelay=True)
        rospy.Subscriber("task_allocation", TaskAllocation, self.on_allocation, queue_size=100, tcp_nodelay=True)
        rospy.Subscriber("mission_result", MissionResult, self.on_result, queue_size=1)
        rospy.Subscriber("tick_report", TickReport, self.on_report, queue_size=100, tcp_nodelay=True)
        rospy.Subscriber("failure", FailureNotice, self.on_failure, queue_size=10, tcp_nodelay=True)

    def on_report(self, msg):
        with self.lock:
            if self.trigger == "environment_ready" and msg.reporter == "environment" and msg.kind == msg.READY:
                self.fire([self.whom + "_node"], "the environment's READY")

    def on_result(self, msg):
        # A stopped process ignores roslaunch's SIGINT (15 s of grace): end our own at once.
        if self.sig == STOP:
            for node in self.victims:
                pid = self.launch.node_pid(node)
                if pid is not None:
                    os.kill(pid, signal.SIGKILL)

    def fire(self, nodes, why, signal_now=True):
        if self.done:
            return
        self.done = True
        if "planner" in nodes:
            self.planner_pid_before = self.launch.node_pid("planner")
        self.kill_tick, self.kill_wall, self.note = self.tick, time.time(), why
        for node in nodes:
            pid = self.launch.node_pid(node)
            if pid is not None:
                if signal_now:
                    os.kill(pid, self.sig)
                self.victims.append(node)

    def busiest(self, count):
        live = [a for a in self.world.agents if a.agent not in self.failed and a.state != a.BROKEN]
        live.sort(key=lambda a: (-len(a.allocated_tasks), a.agent))
        return [a.agent + "_node" for a in live[:count]]

    def on_tick(self, msg):
        with self.lock:
            self.tick = msg.tick
            if not self.agent_pids and self.world is not None:
                for a in self.world.agents:
                    pid = self.launch.node_pid(a.agent + "_node")
                    if pid is not None:
                        self.agent_pids[a.agent + "_node"] = pid
            if self.trigger[0] == "tick" and msg.tick >= self.trigger[1] and self.world is not None:
                if self.whom == "environment":
                    self.freeze_probe_then_kill("environment", "tick %d" % msg.tick)
                elif self.whom in ("planner", "mission_end") + INFRASTRUCTURE:
                    self.fire([self.whom], "tick %d" % msg.tick)
                elif self.whom == "roslaunch":  # Ctrl-C: the signal to the whole process group
                    if not self.done:
                        self.done, self.kill_tick, self.note = True, msg.tick, "tick %d" % msg.tick
                        self.victims.append("roslaunch")
                        os.killpg(self.launch.proc.pid, signal.SIGINT)
                else:
                    self.fire(self.busiest(2 if self.whom == "two_busiest" else 1), "tick %d" % msg.tick)

    def on_world(self, msg):
        with self.lock:
            # World states never go back in time (a respawned node republishing an older one would
            # hand the planner, rosbag and the viz a stale world).
            if self.world is not None and msg.tick < self.world.tick:
                self.regressions.append((self.world.tick, msg.tick))
                return
            self.world = msg
            self.failed.update(msg.broken_agents)
            if self.trigger == "replan_pending" and msg.replan_pending:
                self.fire([self.whom], "re-plan of tick %d pending" % msg.replan_requested_tick)

    def on_help(self, msg):
        with self.lock:
            if self.trigger != "help_request" or self.done:
                return
            if self.whom in INFRASTRUCTURE:
                self.fire([self.whom], "help request %d of %s" % (msg.request_id, msg.requester))
            elif self.whom == "requester":
                # Frozen at once (SIGSTOP), so whether its negotiation of this request was still
                # open can be read off the topics before it is killed (the environment sees the
                # crash only at the SIGKILL: the connection drops then).
                node = msg.requester + "_node"
                pid = self.agent_pids.get(node) or self.launch.node_pid(node)
                os.kill(pid, signal.SIGSTOP)
                self.fire([node], "help request %d of %s" % (msg.request_id, msg.requester), signal_now=False)
                threading.Timer(0.5, self.kill_frozen, (pid, msg.request_id)).start()
            else:  # a live agent that is neither asking nor the failed one: it never replies
                names = sorted(a.agent for a in self.world.agents if a.agent != msg.requester
                               and a.agent not in self.failed and a.state != a.BROKEN)
                failed_now = set(self.world.broken_agents)
                names = [n for n in names if n not in failed_now]
                self.fire([names[0] + "_node"], "help request of %s" % msg.requester)

    def freeze_probe_then_kill(self, node, why):
        """Frozen first (SIGSTOP), so the world stands still: the clock cannot close a tick without
        the environment, and no agent publishes a state without a tick. A subscriber that joins
        then hears only what the agents' publishers latched, which is all a respawned environment
        gets of the states sent while it was down; then the SIGKILL."""
        if self.done:
            return
        pid = self.launch.node_pid(node)
        if pid is None:
            return
        os.kill(pid, signal.SIGSTOP)
        self.fire([node], why, signal_now=False)
        live = {a.agent for a in self.world.agents if a.agent not in self.failed and a.state != a.BROKEN}
        threading.Timer(0.5, self.probe_latched_then_kill, (pid, live)).start()

    def probe_latched_then_kill(self, pid, live):
        import rospy
        from glocal_msgs.msg import AgentState
        cv = threading.Condition()

        def on_state(msg):
            with cv:
                # A latched publisher says so in its connection header; what it sends on
                # connecting is its last message.
                if msg._connection_header.get("latching") == "1":
                    self.latched_heard.add(msg.agent)
                cv.notify_all()
        sub = rospy.Subscriber("agent_state", AgentState, on_state, queue_size=100)
        with cv:
            cv.wait_for(lambda: live <= self.latched_heard, 5.0)
        sub.unregister()
        self.latched_expected = live
        os.kill(pid, signal.SIGKILL)

    def kill_frozen(self, pid, request_id):
        with self.lock:
            self.open_at_death = request_id not in self.allocations
            self.sigkill_wall = time.time()
        os.kill(pid, signal.SIGKILL)

    def on_failure(self, msg):
        with self.lock:
            if self.trigger != "failure_notice" or self.done or self.world is None:
                return
            # The agent told last (the live ones by index, the victim first) is frozen, so the
            # round cannot be over when the kill lands; it resumes right after, well within
            # agent_timeout_s, so nobody is found hung.
            live = [a.agent for a in self.world.agents if a.agent != msg.agent and a.agent not in self.failed]
            last = max(live, key=lambda name: int(name.rsplit("_", 1)[1]))
            frozen = self.launch.node_pid(last + "_node")
            os.kill(frozen, signal.SIGSTOP)
            time.sleep(0.3)
            self.fire([self.whom], "the failure notice of %s, %s frozen" % (msg.agent, last))
            os.kill(frozen, signal.SIGCONT)

    def on_allocation(self, msg):
        with self.lock:
            self.allocations.add(msg.request_id)
            if self.trigger == "allocation" and msg.winner and msg.winner != msg.negotiator:
                self.fire([msg.winner + "_node"], "%s just won %s from %s" % (msg.winner, msg.task, msg.negotiator))


class Fault(unittest.TestCase):
    CASE = None
    LAUNCH = None
    SIM = None

    def test_case(self):
        approach, failures, trigger, whom, sig = CASES[self.CASE]
        if trigger is None:
            return self.lossy_run(approach, failures, whom)
        with tempfile.TemporaryDirectory() as d:
            result_path = os.path.join(d, "result.yaml")
            params = os.path.join(d, "params.yaml")
            with open(params, "w") as f:
                f.write(PARAMS)
            launch = Launch(self.LAUNCH, ["mission:=problem_1", "approach:=" + approach, "failures:=%d" % failures,
                                          "seed:=3", "result:=" + result_path, "params:=" + params])
            saboteur = Saboteur(launch, trigger, whom, sig)
            try:
                saboteur.start()
            except BaseException:
                try:
                    launch.wait(0.1)  # ends every process of the run
                finally:
                    raise
            r = launch.wait(TIMEOUT_S)
            out = r.stdout
            tail = out[-4000:]
            self.assertTrue(saboteur.done, "the case's moment never came\n" + tail)
            self.assertTrue(saboteur.victims, "nothing to signal\n" + tail)
            if whom in ENDINGS:
                self.assertTrue(os.path.exists(result_path), "no result file\n" + tail)
                with open(result_path) as f:
                    return self.ended_truthfully(yaml.safe_load(f), saboteur, tail)
            self.assertEqual(r.returncode, 0, "the run did not end by itself\n" + tail)
            self.assertTrue(os.path.exists(result_path), "no result file\n" + tail)
            with open(result_path) as f:
                res = yaml.safe_load(f)
            if whom in INFRASTRUCTURE:
                return self.survived_as_undisturbed(res, approach, failures, saboteur, out, d)
        self.assertNotIn("aborted", res)
        self.assertEqual(res["tasks"]["completed"], res["tasks"]["total"], "tasks lost")
        failures_by_agent = {f["agent"]: f for f in res["failures"]}
        injected = [f for f in res["failures"] if f["cause"] == "injected"]
        self.assertEqual(len(injected), failures, res["failures"])
        report = []
        if whom == "planner":
            self.assertGreaterEqual(res["replans"]["planner"], 1)
            self.assertEqual(len(re.findall(r"process\[planner-\d+\]: started", out)), 2,
                             "the planner was not respawned exactly once")
            # Recovery: the kill to the log line of the plan that served the re-plan, wall seconds.
            served = re.findall(r"\[ INFO\] \[(\d+\.\d+)(?:, [\d.]+)?\]: planner: re-plan \d+ \(from tick", out)
            self.assertTrue(served, "no re-plan was served")
            report.append("planner respawned; re-plan served %.2f s after the kill" % (float(served[-1]) - saboteur.kill_wall))
        for node in saboteur.victims:
            if node == "planner":
                continue
            agent = node[:-len("_node")]
            cause = "crash" if sig == KILL else "hang"
            self.assertIn(agent, failures_by_agent, "%s's %s is not in the result" % (agent, cause))
            f = failures_by_agent[agent]
            self.assertEqual(f["cause"], cause)
            self.assertIn(f["repaired_by"], ("agents", "planner", "none"))
            if f["repaired_by"] == "none":
                pass  # it held nothing any more when it was announced
            late = [(t, c["tick"]) for t, c in res["completions"].items()
                    if c["agent"] == agent and c["tick"] >= f["detected_tick"]]
            self.assertEqual(late, [], "completions credited to %s after its %s" % (agent, cause))
            self.assertLessEqual(f["detected_tick"], f["tick"])
            # How long detection took: the kill to the environment's line, wall seconds.
            m = re.search(r"\[ WARN\] \[(\d+\.\d+)(?:, [\d.]+)?\]: environment: %s failed \(%s" % (agent, cause), out)
            self.assertIsNotNone(m, "no detection line for " + agent)
            report.append("%s %s detected in %.2f s (tick %d -> detected %d, announced %d, %s)" % (
                agent, cause, float(m.group(1)) - (saboteur.sigkill_wall or saboteur.kill_wall), saboteur.kill_tick, f["detected_tick"],
                f["tick"], f["repaired_by"]))
        print("\n%s: signalled %s at %s; makespan %d ticks; replans planner %d, agents %d; %s" % (
            self.CASE, ", ".join(saboteur.victims), saboteur.note, res["makespan_ticks"], res["replans"]["planner"],
            res["replans"]["agents"], "; ".join(report)))
        if whom == "requester":
            self.assertTrue(saboteur.open_at_death, "the negotiator had finished that negotiation when it died")


    def survived_as_undisturbed(self, res, approach, failures, saboteur, out, d):
        node = saboteur.victims[0]
        self.assertEqual(len(re.findall(r"process\[%s-\d+\]: started" % node, out)), 2,
                         "the %s was not respawned exactly once\n%s" % (node, out[-3000:]))
        if node == "clock":
            self.assertIn("clock: respawned; resuming at tick", out)
        if node == "environment":
            self.assertIn("environment: respawned; ", out)
            self.assertIn("environment: resumed after tick ", out)
            if saboteur.latched_expected is not None:  # frozen before the kill: what a late joiner hears
                self.assertEqual(saboteur.latched_heard, saboteur.latched_expected,
                                 "a subscriber joining while the environment was down did not get every live "
                                 "agent's latched state (a respawned environment would lose them)")
            if saboteur.trigger == "failure_notice":  # the round it died in was told again
                self.assertIn(", its notices told again", out)
        self.assertEqual(saboteur.regressions, [], "world states went back in time after the %s's respawn" % node)
        sim = self.glocal_sim(approach, failures, os.path.join(d, "sim.yaml"))
        res.pop("wall_time_s")
        self.assertEqual(res, sim, "the run with the %s killed differs from the undisturbed one" % node)
        resumed = re.search(r"environment: resumed after tick \d+(, its notices told again)?", out)
        print("\n%s: killed the %s at %s (tick %d); respawned%s; result equal to glocal_sim's (makespan %d ticks, "
              "replans planner %d, agents %d)" % (self.CASE, node, saboteur.note, saboteur.kill_tick,
                                                  (": " + resumed.group(0)) if resumed else "", res["makespan_ticks"],
                                                  res["replans"]["planner"], res["replans"]["agents"]))

    def glocal_sim(self, approach, failures, sim_path):
        """The undisturbed run's result (deterministic model, every reply awaited), wall time aside."""
        mission = os.path.join(os.path.dirname(self.LAUNCH), "..", "config", "missions", "problem_1.yaml")
        s = subprocess.run([self.SIM, mission, "--approach", approach, "--failures", str(failures), "--seed", "3",
                            "-o", sim_path], capture_output=True, text=True, timeout=120)
        self.assertEqual(s.returncode, 0, s.stderr)
        with open(sim_path) as f:
            sim = yaml.safe_load(f)
        sim.pop("wall_time_s")
        return sim

    def ended_truthfully(self, res, saboteur, tail):
        self.assertIn("shut down before the end", res.get("aborted", ""), tail)
        # The cause when a node died (roslaunch then ends the launch), none for a Ctrl-C.
        died = "the mission_end died; " if saboteur.victims == ["mission_end"] else ""
        self.assertEqual(res["aborted"].startswith("the "), bool(died), res["aborted"])
        self.assertTrue(res["aborted"].startswith(died), res["aborted"])
        self.assertLess(res["tasks"]["completed"], res["tasks"]["total"])
        real = [f for f in res["failures"] if f["cause"] != "injected"]
        self.assertEqual(real, [], "agents stopped by the shutdown recorded as failed\n" + tail)
        # Recorded up to the signal: the tick it was collecting then is at least the one seen.
        collecting = int(re.search(r"while tick (\d+) was being collected", res["aborted"]).group(1))
        self.assertGreaterEqual(collecting, saboteur.kill_tick, "the work up to the signal is missing")
        print("\n%s: %s at %s; result kept %d of %d tasks, aborted: %s" % (
            self.CASE, ", ".join(saboteur.victims), saboteur.note, res["tasks"]["completed"], res["tasks"]["total"],
            res["aborted"]))

    def lossy_run(self, approach, failures, loss):
        with tempfile.TemporaryDirectory() as d:
            ros_path, sim_path = os.path.join(d, "ros.yaml"), os.path.join(d, "sim.yaml")
            params = os.path.join(d, "params.yaml")
            with open(params, "w") as f:
                f.write("message_loss: %r\nenvironment: {stall_timeout_s: 20.0}\n" % loss)
            launch = Launch(self.LAUNCH, ["mission:=problem_1", "approach:=" + approach, "failures:=%d" % failures,
                                          "seed:=3", "result:=" + ros_path, "params:=" + params])
            started = time.time()
            r = launch.wait(TIMEOUT_S)
            wall = time.time() - started
            self.assertEqual(r.returncode, 0, r.stdout[-3000:])
            self.assertTrue(os.path.exists(ros_path), "no result file\n" + r.stdout[-3000:])
            sim = self.glocal_sim(approach, failures, sim_path)
            with open(ros_path) as f:
                ros = yaml.safe_load(f)
        ros.pop("wall_time_s")
        self.assertEqual(ros, sim, "a lossy run's result differs from the loss-free computation")
        dropped = re.search(r"message loss dropped (\d+) of (\d+) agent states", r.stdout)
        self.assertIsNotNone(dropped, "the environment did not report its message loss")
        self.assertGreater(int(dropped.group(1)), 0, "nothing was dropped")
        print("\n%s: %g %% loss (the environment dropped %s of %s agent states), makespan %d ticks as without loss, "
              "replans planner %d, agents %d; wall %.1f s" % (
                  self.CASE, 100 * loss, dropped.group(1), dropped.group(2), ros["makespan_ticks"],
                  ros["replans"]["planner"], ros["replans"]["agents"], wall))


if __name__ == "__main__":
    if sys.argv[1:] == ["--list"]:
        print("\n".join(CASES))
        sys.exit(0)
    if len(sys.argv) not in (3, 4) or sys.argv[2] not in CASES:
        sys.exit("usage: test_faults.py LAUNCH CASE [GLOCAL_SIM] | --list   (cases: %s)" % ", ".join(CASES))
    Fault.LAUNCH, Fault.CASE = sys.argv[1], sys.argv[2]
    Fault.SIM = sys.argv[3] if len(sys.argv) > 3 else os.path.join(HERE, "..", "..", "devel", "lib", "glocal_sim",
                                                                     "glocal_sim")
    # warnings=False: Python's default filters, not unittest's "default", which prints rospy's
    # ResourceWarnings by the hundred and pushes a failure's message out of CI's excerpt.
    unittest.main(argv=sys.argv[:1], verbosity=2, warnings=False)
