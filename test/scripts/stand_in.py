#!/usr/bin/python3
"""A test's stand-in for one node of the system: the clock takes a report only from its reporter's
node and the plan only from the planner (glocal_ros/senders.h), so a test that plays several
participants publishes on /stand_in/<name>/tick_report, /stand_in/<name>/plan and
/stand_in/<name>/world_state, and the node
named <name> (this script, launched with that name; an agent's node is <agent>_node) sends them
on as its own."""
import rospy
from glocal_msgs.msg import Plan, TickReport, WorldState


def main():
    rospy.init_node("stand_in")
    me = rospy.get_name().split("/")[-1]
    if me.endswith("_node"):  # an agent's node stands in for the agent
        me = me[:-len("_node")]
    reports = rospy.Publisher("tick_report", TickReport, queue_size=100, latch=True)
    plan = rospy.Publisher("plan", Plan, queue_size=1, latch=True)
    rospy.Subscriber("/stand_in/%s/tick_report" % me, TickReport, reports.publish, queue_size=100)
    rospy.Subscriber("/stand_in/%s/plan" % me, Plan, plan.publish, queue_size=1)
    world = rospy.Publisher("world_state", WorldState, queue_size=4, latch=True)
    rospy.Subscriber("/stand_in/%s/world_state" % me, WorldState, world.publish, queue_size=4)
    rospy.spin()


if __name__ == "__main__":
    main()
