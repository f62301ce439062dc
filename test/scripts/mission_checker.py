#!/usr/bin/python3
"""rostest checker of one whole mission run, judged from what the nodes publish.

The checker listens to every topic of the run and recomputes, independently of the environment,
what the mission result must say; then it compares the environment's mission_result and result
file with that:
- completions: the first completion of every task as seen on agent_state (agent and tick), the
  makespan (last first completion + 1), the executions (every completion event); capable agents
  only, none after an agent broke;
- failures: as announced on `failure`; the tick of each one lies in eq. 5's window,
  [t_rp + ceil(low m_D), t_rp + floor(high m_D)], with m_D recomputed here from the world state of
  tick t_rp (longest remaining route of a live agent / tick_s), t_rp = 0 for the first failure,
  t_f + local_repair_ticks after a local repair and the new plan's effective tick after a re-plan;
- local repair: every pending task of the failed agent (its allocation in the world state before
  the failure, minus completed tasks) is awarded exactly once, to a live capable agent, at the
  failure tick, and that agent completes it unless it breaks first;
- re-plans: one plan per planner re-plan, effective replan_ticks after its request
  (deterministic model), world_state's replan_pending raised once per re-plan, and every agent
  idle (no tasks, no completions, not moving) from the tick after the agents saw the pending
  re-plan until the plan takes effect;
- partial failures (docs/design.md §11): the victim keeps reporting and working, never completes
  a task needing the capability it lost after the failure, and the tasks negotiated are its
  pending tasks (its state of the failure tick) that need it;
- approach agents: tick 0 is an allocation round in which every task is awarded once, to the
  capable agent nearest to it from the start positions (w = 0, no allocation yet; ties to the
  smaller name) — worked out here — and nobody calls the planner; eq. 5's first t_rp is tick 1;
- approach adaptive: a failure the planner repaired without any negotiation was sent there by
  the strategy (the node logs it); one with negotiations follows the paper's fallback rule.

Wall time (`time: wall`, docs/design.md §16): the clock paced its ticks at tick_s / time_scale
wall seconds (the ticks' arrival here spans at least that times their number); a local repair's
t_rp is the tick at which its round was found over (the result file's `repaired_tick`, after the
failure tick), and the file gives the makespan and each failure in seconds. How many rounds
outlasted their tick (an agent's report that its negotiation is over arriving after a later tick)
is printed: it depends on timing.

Private params: expect_failures (int), planner_replans (int, -1 = any), agent_replans (int,
-1 = any), min_planner_replans (int), single_execution (bool), result_file (str, "" = none),
check_failure_window (bool, default true), expect_reply_policy (str, "" = any), timeout_s (float).
"""
import math
import os
import sys
import threading
import time
import unittest

import rospy
import rostest
import yaml
from glocal_msgs.msg import AgentState, FailureNotice, MissionResult, Plan, TaskAllocation, Tick, TickReport, WorldState


def remaining_makespan_s(world, tasks, v_max):
    """The longest remaining route of a live agent [s] in a world state (eq. 5's m_D in seconds)."""
    broken = set(world.broken_agents)
    worst = 0.0
    for s in world.agents:
        if s.agent in broken or s.state == AgentState.BROKEN:
            continue
        time, at = 0.0, (s.x, s.y)
        for k, name in enumerate(s.allocated_tasks):
            t = tasks[name]
            time += math.hypot(t["position"][0] - at[0], t["position"][1] - at[1]) / v_max + t["duration"]
            if k == 0 and name == s.current_task:
                time -= min(s.work_done_s, t["duration"])
            at = tuple(t["position"])
        worst = max(worst, time)
    return worst


class MissionChecker(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("mission_checker")
        cls.mission = yaml.safe_load(open(rospy.get_param("mission_file")))
        cls.v_max = float(cls.mission["mission"].get("v_max", 10.0))
        cls.tasks = {t["name"]: t for t in cls.mission["tasks"]}
        cls.caps = {a["name"]: set(a["capabilities"]) for a in cls.mission["agents"]}
        cls.order = {a["name"]: i for i, a in enumerate(cls.mission["agents"])}
        cls.need = {t["name"]: t["capability"] for t in cls.mission["tasks"]}
        cls.lock = threading.Lock()
        cls.done = threading.Event()
        cls.result = None
        cls.broken_at = {}      # agent -> tick of its full failure
        cls.lost_at = {}        # agent -> [(tick, capability)] of its partial failures
        cls.notices = []        # (agent, tick, kind, capability) as announced
        cls.states = {}         # (agent, tick) -> AgentState
        cls.worlds = {}         # tick -> WorldState
        cls.allocations = []    # TaskAllocation
        cls.plans = []          # Plan with plan_id > 0
        cls.duplicates = []     # (agent, tick) published twice
        cls.tick_wall = {}      # tick -> wall time it arrived here [s]
        cls.round_ends = {}     # (agent, tick of the round) -> latest tick seen when it reported the round over
        subscribers = {
            "failure": rospy.Subscriber("failure", FailureNotice, cls.on_failure, queue_size=None),
            "agent_state": rospy.Subscriber("agent_state", AgentState, cls.on_state, queue_size=None),
            "world_state": rospy.Subscriber("world_state", WorldState, cls.on_world, queue_size=None),
            "task_allocation": rospy.Subscriber("task_allocation", TaskAllocation, cls.on_allocation, queue_size=None),
            "plan": rospy.Subscriber("plan", Plan, cls.on_plan, queue_size=None),
        }
        rospy.Subscriber("mission_result", MissionResult, cls.on_result, queue_size=1)
        rospy.Subscriber("tick", Tick, cls.on_tick, queue_size=None)
        rospy.Subscriber("tick_report", TickReport, cls.on_report, queue_size=None)
        cls.announce_ready(subscribers)

    @classmethod
    def announce_ready(cls, subscribers):
        """READY to the clock (an observer: benchmark.launch observers:=[mission_checker]) once
        every publisher of the run is connected, so that the checker sees the mission from tick 0."""
        n = len(cls.mission["agents"])
        need = {"agent_state": n, "task_allocation": n, "world_state": 1, "failure": 1, "plan": 1}
        deadline = time.time() + 60
        while time.time() < deadline:
            if all(subscribers[topic].get_num_connections() >= k for topic, k in need.items()):
                break
            time.sleep(0.05)  # waiting for the run's nodes to come up (test set-up only)
        missing = [t for t, k in need.items() if subscribers[t].get_num_connections() < k]
        if missing:
            raise RuntimeError("mission_checker: publishers never connected: %s" % ", ".join(missing))
        cls.ready_pub = rospy.Publisher("tick_report", TickReport, queue_size=1, latch=True)
        cls.ready_pub.publish(TickReport(reporter="mission_checker", tick=0, kind=TickReport.READY))

    @classmethod
    def on_failure(cls, msg):
        with cls.lock:
            cls.notices.append((msg.agent, msg.tick, msg.kind or "full", msg.capability))
            if msg.kind == "partial":
                cls.lost_at.setdefault(msg.agent, []).append((msg.tick, msg.capability))
            else:
                cls.broken_at.setdefault(msg.agent, msg.tick)

    @classmethod
    def on_state(cls, msg):
        with cls.lock:
            if (msg.agent, msg.tick) in cls.states:
                cls.duplicates.append((msg.agent, msg.tick))
            cls.states[(msg.agent, msg.tick)] = msg

    @classmethod
    def on_tick(cls, msg):
        with cls.lock:
            cls.tick_wall.setdefault(msg.tick, time.time())

    @classmethod
    def on_report(cls, msg):
        with cls.lock:
            if msg.kind == TickReport.UPDATE and msg.reporter in cls.caps:
                cls.round_ends[(msg.reporter, msg.tick)] = max(cls.tick_wall, default=0)

    @classmethod
    def on_world(cls, msg):
        with cls.lock:
            cls.worlds[msg.tick] = msg

    @classmethod
    def on_allocation(cls, msg):
        with cls.lock:
            cls.allocations.append(msg)

    @classmethod
    def on_plan(cls, msg):
        with cls.lock:
            if msg.plan_id > 0:
                cls.plans.append(msg)

    @classmethod
    def on_result(cls, msg):
        cls.result = msg
        cls.done.set()

    # ---- what the stream says -----------------------------------------------------------------

    def first_completions(self):
        """task -> (agent, tick) of its first completion; ties in a tick go to the lower agent index."""
        first, events = {}, 0
        for (agent, tick), s in sorted(self.states.items(), key=lambda kv: (kv[0][1], self.order[kv[0][0]])):
            for task in s.completed_now:
                events += 1
                first.setdefault(task, (agent, tick))
        return first, events

    def can(self, agent, task, tick):
        """Whether `agent` may complete `task` in `tick`: it has the capability and has not lost it
        in a partial failure announced before that tick."""
        need = self.need[task]
        lost = any(c == need and t < tick for t, c in self.lost_at.get(agent, []))
        return need in self.caps[agent] and not lost

    def world(self, tick):
        self.assertIn(tick, self.worlds, "the checker missed world_state %d" % tick)
        return self.worlds[tick]

    # ---- the test -----------------------------------------------------------------------------

    def test_mission(self):
        timeout = rospy.get_param("~timeout_s", 120.0)
        self.assertTrue(self.done.wait(timeout), "no mission_result within %.0f s" % timeout)
        time.sleep(0.5)  # wall time: /clock stops with the mission; late states and allocations arrive
        with self.lock:
            self.check_all()

    def check_all(self):
        r = self.result
        total = len(self.mission["tasks"])
        last_tick = max(t for _, t in self.states)
        missing = [t for t in range(last_tick + 1) if t not in self.worlds and t < last_tick]
        self.assertEqual(missing, [], "the checker missed world states: its checks would be blind there")
        self.assertEqual(self.duplicates, [], "an agent published two states for one tick")
        for agent in self.caps:
            end = self.broken_at.get(agent, last_tick)
            gaps = [t for t in range(end + 1) if (agent, t) not in self.states]
            self.assertEqual(gaps, [], "the checker missed states of %s" % agent)

        # Completions, from the agents' own reports.
        first, events = self.first_completions()
        self.assertEqual(sorted(first), sorted(self.need), "tasks never reported complete by any agent")
        self.assertEqual(r.tasks_total, total)
        self.assertEqual(r.tasks_completed, total)
        self.assertEqual({c.task: (c.agent, c.tick) for c in r.completions}, first,
                         "result completions differ from the agents' reports")
        self.assertEqual(r.makespan_ticks, max(t for _, t in first.values()) + 1)
        self.assertEqual(r.executions, events, "executions differ from the completion events reported")
        if rospy.get_param("~single_execution", False):
            self.assertEqual(r.executions, total, "some task was executed more than once")
        for task, (agent, tick) in first.items():
            self.assertTrue(self.can(agent, task, tick), "%s done by %s without capability" % (task, agent))
        for (agent, tick), s in self.states.items():
            for task in s.completed_now:
                self.assertTrue(self.can(agent, task, tick), "%s done by %s at %d without capability" % (task, agent, tick))
            if agent in self.broken_at:
                self.assertLessEqual(tick, self.broken_at[agent], "%s reported tick %d after it broke" % (agent, tick))

        policy = rospy.get_param("~expect_reply_policy", "")
        if policy:
            self.assertEqual(rospy.get_param("agent/reply_policy"), policy, "the run did not use the reply policy under test")

        # Failures.
        self.assertEqual(len(r.failures), rospy.get_param("~expect_failures"))
        self.assertEqual(sorted((f.agent, f.tick, f.kind, f.capability) for f in r.failures), sorted(self.notices))
        kind = rospy.get_param("environment/failure_kind")
        for f in r.failures:
            if kind in ("full", "partial"):
                self.assertEqual(f.kind, kind, "failure_kind %s" % kind)
            if f.kind == "partial":
                self.assertIn(f.capability, self.caps[f.agent], "%s lost a capability it never had" % f.agent)
                self.assertTrue(any(s.agent == f.agent for s in self.world(f.tick + 1).agents
                                    if s.state != AgentState.BROKEN), "a partial victim left the mission")
        for f in r.failures:
            self.assertIn(f.repaired_by, ("agents", "planner"))
        self.assertEqual(r.replans_planner + r.replans_agents, len(r.failures))
        self.assertEqual(r.replans_agents, sum(f.repaired_by == "agents" for f in r.failures))
        planner = rospy.get_param("~planner_replans", -1)
        agents = rospy.get_param("~agent_replans", -1)
        if planner >= 0:
            self.assertEqual(r.replans_planner, planner, "planner re-plans")
        if agents >= 0:
            self.assertEqual(r.replans_agents, agents, "local repairs")
        self.assertGreaterEqual(r.replans_planner, rospy.get_param("~min_planner_replans", 0))

        if rospy.get_param("approach") == "agents":
            self.check_allocation_round(first)
        self.check_local_repairs(r, first)
        self.check_replans(r)
        if rospy.get_param("~check_failure_window", True):
            self.check_failure_ticks(r)
        self.check_result_file(r)
        if rospy.get_param("time") == "wall":
            self.check_wall_time(r)

    def check_allocation_round(self, first):
        """Approach agents: the round of tick 0, recomputed from the mission alone."""
        round0 = [a for a in self.allocations if a.tick == 0]
        self.assertEqual(sorted(a.task for a in round0), sorted(self.need), "tick 0 must allocate every task once")
        for a in round0:
            task = self.tasks[a.task]
            best = min((math.hypot(ag["position"][0] - task["position"][0], ag["position"][1] - task["position"][1]),
                        ag["name"]) for ag in self.mission["agents"] if task["capability"] in ag["capabilities"])
            self.assertEqual(a.winner, best[1], "%s: the nearest capable agent is %s" % (a.task, best[1]))
            doer, tick = first[a.task]
            if a.winner not in self.broken_at and a.winner not in self.lost_at:
                self.assertEqual(doer, a.winner, "%s allocated to %s but completed by %s" % (a.task, a.winner, doer))
        self.assertEqual(self.plans, [], "approach agents published a re-plan")

    def check_local_repairs(self, r, first):
        approach = rospy.get_param("approach")
        for f in r.failures:
            awarded = [a for a in self.allocations if a.tick == f.tick]
            if approach == "planner":
                self.assertEqual(awarded, [], "the planner approach negotiated")
                continue
            if approach == "adaptive" and f.repaired_by == "planner" and not awarded:
                continue  # the strategy sent it to the planner at once
            if f.kind == "partial":
                # The victim's pending tasks (its state of the failure tick) that need the capability.
                own = self.states[(f.agent, f.tick)]
                done = set(self.world(f.tick).completed_tasks)
                pending = sorted(t for t in own.allocated_tasks if t not in done and self.need[t] == f.capability)
            else:
                before = self.world(f.tick - 1) if f.tick > 0 else None
                own = next(s for s in before.agents if s.agent == f.agent) if before else None
                done = set(before.completed_tasks) if before else set()
                pending = sorted(t for t in (own.allocated_tasks if own else []) if t not in done)
            negotiated = sorted(a.task for a in awarded)
            self.assertEqual(negotiated, pending, "failure of %s at %d: negotiated tasks" % (f.agent, f.tick))
            won = [a for a in awarded if a.winner]
            if f.repaired_by == "agents":
                self.assertEqual(len(won), len(awarded), "a local repair with a failed negotiation")
            else:
                self.assertLess(len(won), len(awarded), "the planner was called although every negotiation succeeded")
            for a in won:
                self.assertTrue(self.can(a.winner, a.task, f.tick + 1), "%s awarded to incapable %s" % (a.task, a.winner))
                self.assertNotIn(a.winner, [x.agent for x in r.failures if x.tick <= f.tick and x.kind != "partial"])
                if f.repaired_by == "agents" and a.task not in done:
                    doer, tick = first[a.task]
                    broke = self.broken_at.get(a.winner)
                    # A later re-plan redistributes every unfinished task, and a later partial
                    # failure of the winner may take the task from it: then anybody may do it.
                    moved = any(f.tick < x.tick < tick and (x.repaired_by == "planner" or
                                                            (x.kind == "partial" and x.agent == a.winner))
                                for x in r.failures)
                    if (broke is None or broke > tick) and not moved:
                        self.assertEqual(doer, a.winner, "%s awarded to %s but completed by %s" % (a.task, a.winner, doer))

    def check_replans(self, r):
        plans = sorted(self.plans, key=lambda p: p.requested_tick)
        self.assertEqual(len(plans), r.replans_planner, "plans published vs planner re-plans")
        rises = sum(1 for t in sorted(self.worlds) if self.worlds[t].replan_pending and
                    not (t - 1 in self.worlds and self.worlds[t - 1].replan_pending))
        self.assertEqual(rises, r.replans_planner, "replan_pending raised vs planner re-plans")
        deterministic = rospy.get_param("replan_model") == "deterministic"
        for p in plans:
            req, eff = p.requested_tick, p.effective_tick
            self.assertIn(req, [f.tick for f in r.failures], "a re-plan requested at a tick without failure")
            if not deterministic:
                continue
            self.assertEqual(eff, req + rospy.get_param("replan_ticks"))
            self.assertTrue(self.world(req + 1).replan_pending, "re-plan of %d not pending in world %d" % (req, req + 1))
            # Agents see the pending re-plan in world(req + 1) and idle from tick req + 2 on.
            for t in range(req + 2, eff):
                for (agent, tick), s in self.states.items():
                    if tick != t:
                        continue
                    prev = self.states.get((agent, t - 1))
                    self.assertEqual(list(s.allocated_tasks), [], "%s kept tasks at tick %d during a re-plan" % (agent, t))
                    self.assertEqual(list(s.completed_now), [], "%s completed a task during a re-plan" % agent)
                    self.assertEqual((s.x, s.y), (prev.x, prev.y), "%s moved at tick %d during a re-plan" % (agent, t))

    def check_failure_ticks(self, r):
        low = rospy.get_param("environment/failure_window_low")
        high = rospy.get_param("environment/failure_window_high")
        repair = rospy.get_param("environment/local_repair_ticks")
        tick_s = rospy.get_param("tick_s")
        plans = {p.requested_tick: p for p in self.plans}
        t_rp = 1 if rospy.get_param("approach") == "agents" else 0  # after the allocation round
        for f in sorted(r.failures, key=lambda f: f.tick):
            m_d = remaining_makespan_s(self.world(t_rp), self.tasks, self.v_max) / tick_s
            lo = t_rp + math.ceil(low * m_d)
            hi = t_rp + max(math.ceil(low * m_d), math.floor(high * m_d))
            self.assertTrue(lo <= f.tick <= hi, "failure of %s at %d outside eq. 5's window [%d, %d] (t_rp %d, m_D %.2f)"
                            % (f.agent, f.tick, lo, hi, t_rp, m_d))
            if f.repaired_by == "agents":
                t_rp = self.repaired_tick(f) if rospy.get_param("time") == "wall" else f.tick + repair
            else:
                self.assertIn(f.tick, plans)
                t_rp = plans[f.tick].effective_tick or self.delivered_tick(f.tick)

    def result_file(self):
        path = rospy.get_param("~result_file", "")
        self.assertTrue(path and os.path.exists(path), "wall time is checked from the result file: none at '%s'" % path)
        return yaml.safe_load(open(path))

    def repaired_tick(self, f):
        """Wall time: the tick at which the round of local repair `f` was found over (its t_rp)."""
        record = next(x for x in self.result_file()["failures"] if (x["agent"], x["tick"]) == (f.agent, f.tick))
        self.assertGreater(record["repaired_tick"], f.tick, "a round is found over at a later tick than its own")
        return record["repaired_tick"]

    def delivered_tick(self, requested):
        """Real-time model (a plan effective on arrival, effective_tick 0): the tick the re-plan of
        `requested` took effect, its t_rp, from the result file's replan_intervals."""
        interval = next(i for i in self.result_file()["replan_intervals"] if i["requested_tick"] == requested)
        self.assertGreater(interval["effective_tick"], requested)
        return interval["effective_tick"]

    def check_wall_time(self, r):
        data = self.result_file()
        tick_s, scale = rospy.get_param("tick_s"), rospy.get_param("time_scale")
        self.assertEqual((data["time"], data["time_scale"]), ("wall", scale))
        self.assertAlmostEqual(data["makespan_s"], r.makespan_ticks * tick_s)
        for f in data["failures"] or []:
            self.assertAlmostEqual(f["time_s"], f["tick"] * tick_s)
        # Nothing waits for a barrier, nor goes faster than the pace: n ticks take n - 1 periods.
        ticks = sorted(self.tick_wall)
        period = tick_s / scale
        span = self.tick_wall[ticks[-1]] - self.tick_wall[ticks[0]]
        self.assertGreaterEqual(span, 0.95 * period * (ticks[-1] - ticks[0]),
                                "%d ticks in %.2f s: faster than one per %.3f s" % (len(ticks), span, period))
        spanning = sum(1 for (agent, t), seen in self.round_ends.items() if seen > t)
        print("mission_checker: wall time: %d ticks in %.1f s (period %.3f s); %d of %d negotiation ends came "
              "after a later tick had started" % (len(ticks), span, period, spanning, len(self.round_ends)))

    def check_result_file(self, r):
        path = rospy.get_param("~result_file", "")
        if not path:
            return
        self.assertTrue(os.path.exists(path), "no result file " + path)
        data = yaml.safe_load(open(path))
        self.assertEqual(data["makespan_ticks"], r.makespan_ticks)
        self.assertEqual(data["approach"], rospy.get_param("approach"))
        self.assertEqual(data["tasks"], {"total": r.tasks_total, "completed": r.tasks_completed, "executions": r.executions})
        self.assertEqual(data["replans"], {"planner": r.replans_planner, "agents": r.replans_agents})
        self.assertEqual([(f["agent"], f["tick"], f["repaired_by"], f["kind"], f.get("capability", ""))
                          for f in data["failures"] or []],
                         [(f.agent, f.tick, f.repaired_by, f.kind, f.capability) for f in r.failures])
        self.assertEqual({k: (v["agent"], v["tick"]) for k, v in data["completions"].items()},
                         {c.task: (c.agent, c.tick) for c in r.completions})


if __name__ == "__main__":
    rostest.rosrun("glocal_system_tests", "mission_checker", MissionChecker, sys.argv)
