#!/usr/bin/python3
"""Summarize a recorded GLocal run (record:=true): ticks, failures, negotiations, re-plans, result.

usage: scripts/summarize_bag.py RUN.bag   (source devel/setup.bash first: it needs glocal_msgs)
"""
import collections
import sys

import rosbag


def main():
    if len(sys.argv) == 2 and sys.argv[1] in ("-h", "--help"):
        print(__doc__.strip())
        return
    if len(sys.argv) != 2:
        sys.exit(__doc__.strip())
    try:
        bag = rosbag.Bag(sys.argv[1])
    except Exception as e:  # rosbag raises several types for missing/corrupt files
        sys.exit("summarize_bag: cannot open %s: %s" % (sys.argv[1], e))
    counts = collections.Counter()
    ticks = []
    failures, plans, allocations = [], [], []
    result = None
    with bag:
        for topic, msg, _ in bag.read_messages():
            name = topic.lstrip("/")
            counts[name] += 1
            if name == "tick":
                ticks.append(msg.tick)
            elif name == "failure":
                failures.append((msg.tick, msg.agent))
            elif name == "plan":
                plans.append((msg.plan_id, msg.requested_tick, msg.effective_tick, msg.makespan_s, msg.planning_wall_time_s))
            elif name == "task_allocation":
                allocations.append((msg.tick, msg.task, msg.negotiator, msg.winner or "(failed)"))
            elif name == "mission_result":
                result = msg
    print("bag: %s" % sys.argv[1])
    if ticks:
        print("ticks: %d .. %d (%d tick messages)" % (min(ticks), max(ticks), len(ticks)))
    print("messages: " + ", ".join("%s %d" % kv for kv in sorted(counts.items())))
    for plan_id, req, eff, makespan, wall in plans:
        when = "initial" if plan_id == 0 else "requested at tick %d, effective %s" % (
            req, ("at tick %d" % eff) if eff else "on arrival")
        print("plan %d (%s): makespan %.1f s, planned in %.3f s" % (plan_id, when, makespan, wall))
    for tick, agent in failures:
        local = [a for a in allocations if a[0] == tick]
        won = sum(1 for a in local if a[3] != "(failed)")
        print("failure: %s at tick %d; %d tasks negotiated, %d re-allocated by agents" % (agent, tick, len(local), won))
        for _, task, negotiator, winner in local:
            print("    %s: negotiated by %s -> %s" % (task, negotiator, winner))
    if result:
        print("result: %s/%s seed %d: makespan %d ticks, %d/%d tasks, %d executions, re-plans planner %d agents %d" % (
            result.mission, result.approach, result.seed, result.makespan_ticks, result.tasks_completed,
            result.tasks_total, result.executions, result.replans_planner, result.replans_agents))
    else:
        print("result: none in the bag (the run did not finish while recording)")


if __name__ == "__main__":
    main()
