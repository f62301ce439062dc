#!/usr/bin/python3
"""rostest: the viz node draws a negotiation from its three messages (docs/design.md, the viz node).

The tester publishes a world state of tick 5, then a help request of agent_0 for task_0, a
reply of agent_1 and the allocation that ends the negotiation, and after each waits for the
frame it must cause: task_0 highlighted (drawn larger than the other tasks) from the request
alone, an arrow from agent_0 to agent_1 once agent_1 replied willing, and neither once the
allocation closed the negotiation. Positions come from the mission file, not from the viz.
"""
import sys
import threading
import time
import unittest

import rospy
import rostest
import yaml
from glocal_msgs.msg import AgentState, HelpRequest, TaskAllocation, WillingnessReply, WorldState
from visualization_msgs.msg import MarkerArray

TICK = 5
WAIT_S = 15.0


class VizNegotiation(unittest.TestCase):
    def test_negotiation_is_drawn_from_its_messages(self):
        rospy.init_node("viz_negotiation_tester")
        with open(rospy.get_param("mission_file")) as f:
            mission = yaml.safe_load(f)
        agents = {a["name"]: a["position"] for a in mission["agents"]}
        tasks = [t["name"] for t in mission["tasks"]]
        frames = []
        cv = threading.Condition()

        def on_markers(msg):
            with cv:
                frames.append(msg)
                cv.notify_all()

        rospy.Subscriber("markers", MarkerArray, on_markers, queue_size=100)
        pubs = {
            "world": rospy.Publisher("world_state", WorldState, queue_size=10, latch=True),
            "help": rospy.Publisher("help_request", HelpRequest, queue_size=10, latch=True),
            "reply": rospy.Publisher("willingness_reply", WillingnessReply, queue_size=10, latch=True),
            "allocation": rospy.Publisher("task_allocation", TaskAllocation, queue_size=10, latch=True),
        }
        deadline = time.time() + 30
        while any(p.get_num_connections() < 1 for p in pubs.values()) and time.time() < deadline:
            time.sleep(0.05)  # waiting for the viz node to subscribe (test set-up only)
        for name, p in pubs.items():
            self.assertGreaterEqual(p.get_num_connections(), 1, "the viz node never subscribed to %s" % name)

        def wait_frame(what, ok):
            """The first frame after now for which ok(markers by ns and id) holds."""
            with cv:
                start = len(frames)
                found = cv.wait_for(lambda: any(ok(by_ns(f)) for f in frames[start:]), WAIT_S)
            self.assertTrue(found, "no frame showed " + what)

        def by_ns(frame):
            out = {}
            for m in frame.markers[1:]:
                out.setdefault(m.ns, {})[m.id] = m
            return out

        def highlighted(markers):
            sizes = {tasks[i]: m.scale.x for i, m in markers.get("tasks", {}).items()}
            others = [s for t, s in sizes.items() if t != "task_0"]
            return bool(others) and "task_0" in sizes and sizes["task_0"] > 1.5 * max(others)

        def arrows(markers):
            return [((m.points[0].x, m.points[0].y), (m.points[1].x, m.points[1].y))
                    for m in markers.get("negotiations", {}).values()]

        world = WorldState(tick=TICK)
        for name, (x, y) in agents.items():
            world.agents.append(AgentState(agent=name, tick=TICK, x=x, y=y, state=AgentState.IDLE))
        pubs["world"].publish(world)
        wait_frame("the world state of tick %d" % TICK,
                   lambda m: "tick %d" % TICK in m["status"][0].text and not highlighted(m))

        pubs["help"].publish(HelpRequest(request_id=1, requester="agent_0", task="task_0", capability="sonar",
                                         tick=TICK))
        wait_frame("task_0 highlighted after the help request", lambda m: highlighted(m) and not arrows(m))

        pubs["reply"].publish(WillingnessReply(request_id=1, requester="agent_0", responder="agent_1", task="task_0",
                                               willingness=0.5, utility=0.01, tick=TICK))
        a0, a1 = agents["agent_0"], agents["agent_1"]

        def one_arrow_0_to_1(m):
            got = arrows(m)
            return highlighted(m) and len(got) == 1 and all(
                abs(got[0][0][k] - a0[k]) < 1e-6 and abs(got[0][1][k] - a1[k]) < 1e-6 for k in (0, 1))

        wait_frame("an arrow from agent_0 to agent_1 after agent_1's reply", one_arrow_0_to_1)

        pubs["allocation"].publish(TaskAllocation(request_id=1, negotiator="agent_0", task="task_0", winner="agent_1",
                                                  value=0.51, tick=TICK))
        wait_frame("the negotiation closed after the allocation", lambda m: not highlighted(m) and not arrows(m))


if __name__ == "__main__":
    rostest.rosrun("glocal_system_tests", "viz_negotiation_tester", VizNegotiation, sys.argv)
