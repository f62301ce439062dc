#!/usr/bin/python3
"""The bag recorder's stand-in at the clock's barrier (benchmark.launch record:=true).

  record_ready.py RECORDER TOPIC...

rosbag record cannot report READY, so without this the clock could start before the recorder
is linked and a bag would miss the first ticks. This node asks the recorder itself (its
getBusInfo) which publishers it is linked to and, once it has a link to every publisher the
master lists for each of TOPIC..., reports READY as the clock observer named after this node (record_ready): the clock takes a report only from its reporter.
"""
import sys
import time
import xmlrpc.client


def missing_links(master, recorder, topics, rospy):
    """Topics whose publishers (per the master) the recorder is not yet linked to all of."""
    publishers = {t: set(nodes) for t, nodes in master.getSystemState()[0]}
    info = xmlrpc.client.ServerProxy(master.lookupNode(recorder)).getBusInfo(rospy.get_name())[2]
    linked = {}
    for c in info:  # [id, peer, direction, transport, topic, connected, ...]
        if c[2] == "i" and (len(c) < 6 or c[5]):
            linked.setdefault(c[4], set()).add(c[1])
    return [t for t in topics if not publishers.get(t) or len(linked.get(t, ())) < len(publishers[t])]


def main(argv):
    if len(argv) < 2 or argv[0] in ("-h", "--help"):
        print(__doc__.strip())
        return 0 if argv and argv[0] in ("-h", "--help") else 2
    import rosgraph
    import rospy
    from glocal_msgs.msg import TickReport
    rospy.init_node("record_ready")
    recorder = rospy.resolve_name(argv[0])
    topics = [rospy.resolve_name(t) for t in argv[1:]]
    master = rosgraph.Master(rospy.get_name())
    ready = rospy.Publisher("tick_report", TickReport, queue_size=1, latch=True)
    said = 0.0
    while not rospy.is_shutdown():
        try:
            missing = missing_links(master, recorder, topics, rospy)
        except (OSError, rosgraph.MasterException, xmlrpc.client.Error):
            missing = ["(recorder %s not up yet)" % recorder]
        if not missing:
            break
        if time.time() - said > 10.0:
            rospy.loginfo("record_ready: waiting for the recorder's links to %s", " ".join(missing))
            said = time.time()
        time.sleep(0.1)  # polling another node's links: nothing to wait on (a start-up helper only)
    while ready.get_num_connections() < 1 and not rospy.is_shutdown():
        time.sleep(0.05)
    ready.publish(TickReport(reporter=rospy.get_name().split("/")[-1], tick=0, kind=TickReport.READY))
    rospy.loginfo("record_ready: recorder linked to every publisher; READY sent")
    rospy.spin()
    return 0


if __name__ == "__main__":
    # Without the ROS remapping arguments roslaunch adds (__name:=..., __log:=...).
    sys.exit(main([a for a in sys.argv[1:] if ":=" not in a]))
