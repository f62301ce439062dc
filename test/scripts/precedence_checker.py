#!/usr/bin/python3
"""Judges a run of a mission with the ECTSP extensions (docs/design.md §14) from its result file
and the mission file alone, by this script's own reading of both:

- every task completed, none aborted, the expected number of failures;
- precedence: for every pair (t before s), s's run (its travel) began no earlier than the tick t
  was completed, and both went to one agent -- unless, after t was done, t's agent failed (fully
  or partly) or a global re-plan came (a completed predecessor is satisfied, so s may move on);
- a local repair moved linked tasks as one unit: the failed agent's pending tasks of one group,
  repaired by the agents, were all done by one agent;
- depots: every agent that did not fail stood at a depot at the end (depot_arrivals), no earlier
  than its last completion, and the makespan counts the last arrival:
  makespan_ticks = max(last completion, last arrival) + 1;
- under the planner approach every failure went to the planner;
- without failures, the run's makespan is the plan's: ceil(planned makespan / tick_s), the planned
  makespan recomputed here from plan 0's assignments (each agent at its own speed, through its
  tasks, to the nearest depot).

As a rostest node (precedence.test) it waits for mission_result, then reads ~result_file; as a
script, `precedence_checker.py MISSION.yaml RESULT.yaml [--failures N] [--approach A]` checks a
glocal_sim result (exit 1 naming the broken rule).
"""
import argparse
import math
import sys
import threading
import unittest

import yaml


def check(mission, result, expect_failures=None, approach=None):
    """Returns the list of broken rules (empty: the run is right)."""
    broken = []
    tasks = {t["name"]: t for t in mission["tasks"]}
    agents = [a["name"] for a in mission["agents"]]
    done = result.get("completions", {})
    if result.get("aborted"):
        broken.append("aborted: %s" % result["aborted"])
    missing = sorted(set(tasks) - set(done))
    if missing:
        broken.append("tasks never completed: %s" % ", ".join(missing))
    failures = result.get("failures", [])
    if expect_failures is not None and len(failures) != expect_failures:
        broken.append("%d failures, expected %d" % (len(failures), expect_failures))
    failed_at = {f["agent"]: f["tick"] for f in failures if f.get("kind", "full") == "full"}

    # Precedence groups (union of the pairs), for the unit rule.
    group = {name: name for name in tasks}

    def root(n):
        while group[n] != n:
            n = group[n]
        return n
    for name, t in tasks.items():
        for s in t.get("before", []):
            group[root(s)] = root(name)
            if name not in done or s not in done:
                continue
            a, b = done[name], done[s]
            if b["travel_start_tick"] < a["tick"]:
                broken.append("%s (travel from tick %d) started before its predecessor %s was done (tick %d)"
                              % (s, b["travel_start_tick"], name, a["tick"]))
            # s may move on once t is done: when t's agent fails (fully or partly) or a global re-plan
            # re-plans every unfinished task.
            moved = any(f["tick"] >= a["tick"] and (f["agent"] == a["agent"] or f.get("repaired_by") == "planner")
                        for f in failures)
            if a["agent"] != b["agent"] and not moved:
                broken.append("%s (by %s) and its successor %s (by %s) on different agents, with no failure or re-plan after %s"
                              % (name, a["agent"], s, b["agent"], name))
    for f in failures:
        if f.get("repaired_by") != "agents":
            continue
        units = {}
        for t in f["tasks"]:
            units.setdefault(root(t), []).append(t)
        for unit in units.values():
            doers = {done[t]["agent"] for t in unit if t in done}
            # A later failure may move the unit again; then the rule applies to that failure.
            later = [g for g in failures if g["tick"] > f["tick"] and set(unit) & set(g["tasks"])]
            if len(doers) > 1 and not later:
                broken.append("failure of %s at %d: the linked tasks %s were split over %s"
                              % (f["agent"], f["tick"], ", ".join(unit), ", ".join(sorted(doers))))
    if approach == "planner" and any(f.get("repaired_by") not in ("planner", "none") for f in failures):
        broken.append("planner approach: a failure was not repaired by the planner")

    last = max([c["tick"] for c in done.values()] or [0])
    if mission.get("depots"):
        arrivals = result.get("depot_arrivals")
        if arrivals is None:
            broken.append("a mission with depots but no depot_arrivals in the result")
            arrivals = {}
        for a in agents:
            if a in failed_at:
                continue
            if a not in arrivals:
                broken.append("%s never arrived at a depot" % a)
                continue
            own = [c["tick"] for c in done.values() if c["agent"] == a]
            if own and arrivals[a] < max(own):
                broken.append("%s arrived at its depot (tick %d) before its last completion (tick %d)" % (a, arrivals[a], max(own)))
        last = max([last] + [arrivals[a] for a in arrivals if a not in failed_at])
    if result["makespan_ticks"] != last + 1:
        broken.append("makespan_ticks %d, but the last completion or arrival is at tick %d" % (result["makespan_ticks"], last))
    return broken


def planned_makespan_s(mission, assignments):
    """The makespan of a plan from the start of the mission: {agent: [task names]}."""
    v_max = float(mission["mission"].get("v_max", 10.0))
    tasks = {t["name"]: t for t in mission["tasks"]}
    depots = mission.get("depots", [])
    worst = 0.0
    for a in mission["agents"]:
        speed = float(a.get("speed", 0.0)) or v_max
        x, y = a["position"]
        time = 0.0
        for name in assignments.get(a["name"], []):
            tx, ty = tasks[name]["position"]
            time += math.hypot(tx - x, ty - y) / speed + float(tasks[name].get("duration", 0.0))
            x, y = tx, ty
        if depots:
            time += min(math.hypot(dx - x, dy - y) for dx, dy in depots) / speed
        worst = max(worst, time)
    return worst


class PrecedenceChecker(unittest.TestCase):
    def test_result_file(self):
        import rospy
        from glocal_msgs.msg import MissionResult, Plan
        rospy.init_node("precedence_checker")
        plan0 = {}
        got_plan = threading.Event()

        def on_plan(msg):
            if msg.plan_id == 0 and not plan0:
                plan0.update({a.agent: list(a.tasks) for a in msg.assignments})
                got_plan.set()
        rospy.Subscriber("plan", Plan, on_plan, queue_size=None)
        timeout = rospy.get_param("~timeout_s", 150.0)
        rospy.wait_for_message("mission_result", MissionResult, timeout=timeout)
        with open(rospy.get_param("mission_file")) as f:
            mission = yaml.safe_load(f)
        with open(rospy.get_param("~result_file")) as f:
            result = yaml.safe_load(f)
        expect = rospy.get_param("~expect_failures")
        broken = check(mission, result, expect, rospy.get_param("approach"))
        self.assertEqual(broken, [], "\n".join(broken))
        if expect == 0:
            self.assertTrue(got_plan.wait(5.0), "plan 0 never seen (latched on plan)")
            planned = planned_makespan_s(mission, plan0)
            self.assertEqual(result["makespan_ticks"], math.ceil(planned / result["tick_s"] - 1e-6),
                             "the run's makespan does not match plan 0's %.3f s" % planned)
            return
        self.assertTrue(any(t.get("before") for t in mission["tasks"]), "the mission has no precedence")
        # The seed is chosen so that a failure hits linked pending tasks: the unit rule is exercised.
        linked = {t["name"] for t in mission["tasks"] if t.get("before")} | {s for t in mission["tasks"] for s in t.get("before", [])}
        self.assertTrue(any(len(set(f["tasks"]) & linked) >= 2 for f in result["failures"]),
                        "no failure had two linked pending tasks: pick another seed")


def main():
    if len(sys.argv) > 1 and sys.argv[1].endswith(".yaml"):
        ap = argparse.ArgumentParser()
        ap.add_argument("mission")
        ap.add_argument("result")
        ap.add_argument("--failures", type=int)
        ap.add_argument("--approach")
        args = ap.parse_args()
        with open(args.mission) as f:
            mission = yaml.safe_load(f)
        with open(args.result) as f:
            result = yaml.safe_load(f)
        broken = check(mission, result, args.failures, args.approach)
        for b in broken:
            print("precedence_checker: " + b)
        sys.exit(1 if broken else 0)
    import rostest
    rostest.rosrun("glocal_system_tests", "precedence_checker", PrecedenceChecker, sys.argv)


if __name__ == "__main__":
    main()
