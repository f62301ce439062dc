#!/usr/bin/python3
"""A rogue node for the trust boundary's test (docs/trust.md): seeded, it publishes forged and
malformed messages on every topic the system's nodes subscribe to and calls every service with
forged arguments, under its own name, until the mission result is out or --seconds pass. Where
ROS 1 lets a client claim another caller id (service headers), it also asks for a re-plan in an
agent's name: the planner must drop it, since no planner lock stands behind it.

  rogue_node.py --seed N --mission MISSION.yaml [--seconds S] [--rate HZ]
Prints one line: how many messages and calls it sent, how many calls were answered "granted".
"""
import argparse
import random
import socket
import sys
import time

import rospy
import yaml
from glocal_msgs.msg import (AgentState, Departures, Heartbeat, HelpRequest, MissionResult, Plan, Tick, TickReport,
                             WillingnessReply, WorldResync, WorldState, WorldUpdate)
from glocal_msgs.srv import AssignTask, LockPlanner, LockTask, NotifyFailure, RequestReplan

NUMBERS = [float("nan"), float("inf"), -float("inf"), -1e308, 1e308, -5.0, 0.0, 3.0]
TICKS = [0, 1, 2, 5, 4294967295, 2 ** 31]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--seed", type=int, required=True)
    ap.add_argument("--mission", required=True)
    ap.add_argument("--seconds", type=float, default=120.0)
    ap.add_argument("--rate", type=float, default=40.0, help="messages and calls per second (default 40)")
    args = ap.parse_args([a for a in sys.argv[1:] if ":=" not in a])
    rng = random.Random(args.seed)
    mission = yaml.safe_load(open(args.mission))
    agents = [a["name"] for a in mission["agents"]]
    tasks = [t["name"] for t in mission["tasks"]]
    names = agents + ["intruder", "", "environment", "agent_999", "x" * 5000]
    rospy.init_node("rogue")
    # A call to a node that is going away with the mission may be accepted and never answered:
    # no socket of the rogue's waits longer than this, so it always ends and reports.
    socket.setdefaulttimeout(5.0)
    pick = rng.choice
    # Listed as a clock observer (observers:=[rogue]): tick 0 waits for this READY, so the rogue is
    # there from the start. Its only true report.
    ready = rospy.Publisher("tick_report", TickReport, queue_size=1, latch=True)
    ready.publish(TickReport(reporter="rogue", tick=0, kind=TickReport.READY))

    def number():
        return pick(NUMBERS) if rng.random() < 0.7 else rng.uniform(-1e3, 1e3)

    def task_list():
        return [pick(tasks + ["no_such_task", ""]) for _ in range(pick([0, 1, 3, 2000]))]

    done, ticking = [], []
    # The real result (the rogue hears its own forged ones too: those name no real mission).
    real = mission["mission"]["name"]
    rospy.Subscriber("mission_result", MissionResult, lambda m: m.mission == real and done.append(True))
    # Ticks from the clock only: the rogue hears its own forged ones too.
    rospy.Subscriber("tick", Tick, lambda m: m._connection_header.get("callerid") == rospy.resolve_name("clock")
                     and ticking.append(True), queue_size=1)
    pubs = {
        "agent_state": rospy.Publisher("agent_state", AgentState, queue_size=10),
        "heartbeat": rospy.Publisher("heartbeat", Heartbeat, queue_size=10),
        "world_state": rospy.Publisher("world_state", WorldState, queue_size=10),
        "world_update": rospy.Publisher("world_update", WorldUpdate, queue_size=10),
        "world_resync": rospy.Publisher("world_resync", WorldResync, queue_size=10),
        "plan": rospy.Publisher("plan", Plan, queue_size=10),
        "tick": rospy.Publisher("tick", Tick, queue_size=10),
        "tick_report": ready,
        "tick_state": rospy.Publisher("tick_state", TickReport, queue_size=10),
        "to_relay/help_request": rospy.Publisher("to_relay/help_request", HelpRequest, queue_size=10),
        "to_relay/willingness_reply": rospy.Publisher("to_relay/willingness_reply", WillingnessReply, queue_size=10),
        "help_request": rospy.Publisher("help_request", HelpRequest, queue_size=10),
        "departures": rospy.Publisher("departures", Departures, queue_size=10),
        "mission_result": rospy.Publisher("mission_result", MissionResult, queue_size=10),
    }
    direct_replies = {a: rospy.Publisher(a + "/willingness_reply", WillingnessReply, queue_size=10) for a in agents}

    def state():
        return AgentState(agent=pick(names), tick=pick(TICKS), x=number(), y=number(), state=pick([0, 2, 4, 7, 255]),
                          current_task=pick(tasks + ["bogus"]), work_done_s=number(), allocated_tasks=task_list(),
                          completed_now=task_list())

    def message(kind):
        if kind == "agent_state":
            return state()
        if kind == "heartbeat":
            return Heartbeat(agent=pick(names), seq=rng.randrange(2 ** 32))
        if kind == "world_state":
            return WorldState(tick=pick(TICKS), agents=[state() for _ in range(rng.randrange(3))],
                              completed_tasks=task_list(), broken_agents=[pick(names)], replan_pending=rng.random() < .5,
                              replan_requested_tick=pick(TICKS))
        if kind == "world_update":
            moved = [rng.randrange(len(names) + 3) for _ in range(rng.randrange(3))]
            return WorldUpdate(tick=pick(TICKS), base_tick=pick(TICKS), keyframe=rng.random() < .5, progressed=moved,
                               progressed_x=[number() for _ in moved], progressed_y=[number() for _ in moved],
                               progressed_work_done_s=[number() for _ in moved],
                               changed=[state() for _ in range(rng.randrange(3))], completed_tasks=task_list(),
                               broken_agents=[pick(names)], replan_pending=rng.random() < .5,
                               replan_requested_tick=pick(TICKS))
        if kind == "world_resync":  # in a real agent's name: a keyframe costs every agent the whole world
            return WorldResync(requester=pick(names), held_tick=pick([-1] + TICKS))
        if kind == "plan":
            return Plan(mission=pick(["x", mission["mission"]["name"]]), plan_id=pick([0, 1, 2, 2 ** 63]),
                        requested_tick=pick(TICKS), effective_tick=pick(TICKS), makespan_s=number())
        if kind == "tick":
            return Tick(tick=pick(TICKS), sim_time_s=number())
        if kind in ("tick_report", "tick_state"):
            return TickReport(reporter=pick(names), tick=pick(TICKS), kind=pick([0, 1, 2, 9]), awaited=[pick(names)])
        if kind in ("to_relay/help_request", "help_request"):
            return HelpRequest(request_id=rng.randrange(2 ** 63), requester=pick(names), task=pick(tasks + ["bogus"]),
                               capability="x", x=number(), y=number(), duration_s=number(), tick=pick(TICKS))
        if kind == "to_relay/willingness_reply":
            return reply()
        if kind == "departures":
            return Departures(agents=[pick(names) for _ in range(3)])
        return MissionResult(mission="forged_" + real, aborted=pick(["", "forged"]))

    def reply():
        return WillingnessReply(request_id=rng.randrange(2 ** 63), requester=pick(agents), responder=pick(names),
                                task=pick(tasks), willingness=number(), utility=number(), tick=pick(TICKS))

    def call():
        kind = rng.randrange(6)
        if kind == 0:
            return rospy.ServiceProxy("lock_task", LockTask)(pick(names), pick(tasks + ["bogus"]), rng.random() < .8).granted
        if kind == 1:
            return rospy.ServiceProxy("lock_planner", LockPlanner)(pick(names), rng.random() < .8).granted
        if kind == 2:
            return rospy.ServiceProxy("request_replan", RequestReplan)(pick(names), pick(TICKS)).accepted
        if kind == 3:  # in an agent's name (ROS 1 lets a client set its caller id): no lock stands behind it
            who = pick(agents)
            proxy = rospy.ServiceProxy("request_replan", RequestReplan,
                                       headers={"callerid": rospy.resolve_name(who + "_node")})
            proxy(who, pick(TICKS))
            return False
        if kind == 4:
            return rospy.ServiceProxy(pick(agents) + "/notify_failure", NotifyFailure)(
                failed_agent=pick(names), tick=pick(TICKS), cause=pick(["injected", "crash", "hang", "?"]),
                kind=pick(["full", "partial", "allocation"]), capability=pick(["", "camera"]), tasks=task_list()).ack
        return rospy.ServiceProxy(pick(agents) + "/assign_task", AssignTask)(
            negotiator=pick(names), task=pick(tasks + ["bogus"]), request_id=rng.randrange(2 ** 63),
            tick=pick(TICKS)).accepted

    sent = calls = granted = 0
    deadline = time.time() + args.seconds
    while not done and time.time() < deadline and not rospy.is_shutdown():
        if not ticking:  # a latched topic keeps only the last message: the READY again until tick 0
            ready.publish(TickReport(reporter="rogue", tick=0, kind=TickReport.READY))
        if rng.random() < 0.7:
            kind = pick(sorted(pubs) + ["direct_reply"])
            if kind == "direct_reply":
                direct_replies[pick(agents)].publish(reply())
            else:
                pubs[kind].publish(message(kind))
            sent += 1
        else:
            try:
                granted += bool(call())
                calls += 1
            except (rospy.ServiceException, rospy.ROSException, ValueError, TypeError, OverflowError, OSError):
                calls += 1  # the service went away with the mission, or refused to take the request
        time.sleep(1.0 / args.rate)
    print("rogue: %d messages, %d calls, %d granted" % (sent, calls, granted))


if __name__ == "__main__":
    main()
