#!/usr/bin/python3
"""rostest: the environment's task and planner locks under concurrent requests."""
import sys
import threading
import unittest

import rospy
import rostest
from glocal_msgs.srv import LockPlanner, LockTask


def race(n, call):
    """Run call(i) from n threads released at once; return the results by i."""
    start = threading.Barrier(n)
    results = [None] * n

    def run(i):
        start.wait()
        results[i] = call(i)

    threads = [threading.Thread(target=run, args=(i,)) for i in range(n)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    return results


def as_node(service, kind, name):
    """A client of `service` that calls in the name of node `name`: rospy lets a client set its
    caller id, so the test can stand in for every agent (and shows what the boundary cannot stop)."""
    node = name + "_node" if name.startswith("agent_") else name  # an agent's node is <agent>_node
    return rospy.ServiceProxy(service, kind, headers={"callerid": rospy.resolve_name(node)})


class Locks(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("lock_tester")
        rospy.wait_for_service("lock_task", 20)
        rospy.wait_for_service("lock_planner", 20)

    def test_task_lock_exclusive(self):
        for task in ("task_0", "task_1", "task_2"):
            def call(i):
                return as_node("lock_task", LockTask, "agent_%d" % i)("agent_%d" % i, task, True)
            results = race(10, call)
            winners = [i for i, r in enumerate(results) if r.granted]
            self.assertEqual(len(winners), 1, "task %s: %s" % (task, winners))
            holder = "agent_%d" % winners[0]
            self.assertTrue(all(r.holder == holder for r in results))
            other = "agent_%d" % ((winners[0] + 1) % 10)
            self.assertFalse(as_node("lock_task", LockTask, other)(other, task, False).granted)  # only the holder releases
            self.assertTrue(as_node("lock_task", LockTask, holder)(holder, task, False).granted)
            self.assertTrue(as_node("lock_task", LockTask, other)(other, task, True).granted)

    def test_planner_lock_exclusive(self):
        def call(i):
            return as_node("lock_planner", LockPlanner, "agent_%d" % i)("agent_%d" % i, True)
        results = race(10, call)
        winners = [i for i, r in enumerate(results) if r.granted]
        self.assertEqual(len(winners), 1, winners)
        holder = "agent_%d" % winners[0]
        other = "agent_%d" % ((winners[0] + 1) % 10)
        lock_other = as_node("lock_planner", LockPlanner, other)
        self.assertFalse(lock_other(other, True).granted)
        self.assertEqual(lock_other(other, True).holder, holder)
        self.assertTrue(as_node("lock_planner", LockPlanner, holder)(holder, False).granted)
        self.assertTrue(lock_other(other, True).granted)

    def test_an_intruder_gets_no_lock(self):
        # A name not in the mission, from its own node or from an agent's; an agent's name from
        # another node; a task not in the mission. None is granted, none changes a lock.
        calls = [
            (as_node("lock_task", LockTask, "intruder"), ("intruder", "task_5", True)),
            (as_node("lock_task", LockTask, "agent_3"), ("intruder", "task_5", True)),
            (rospy.ServiceProxy("lock_task", LockTask), ("agent_3", "task_5", True)),  # from lock_tester
            (as_node("lock_task", LockTask, "agent_3"), ("agent_3", "no_such_task", True)),
        ]
        for proxy, args in calls:
            r = proxy(*args)
            self.assertFalse(r.granted, args)
            self.assertEqual(r.holder, "", args)
        # task_5 is still free for a real agent.
        self.assertTrue(as_node("lock_task", LockTask, "agent_4")("agent_4", "task_5", True).granted)
        for proxy, args in [(as_node("lock_planner", LockPlanner, "intruder"), ("intruder", True)),
                            (rospy.ServiceProxy("lock_planner", LockPlanner), ("agent_3", True))]:
            self.assertFalse(proxy(*args).granted, args)


if __name__ == "__main__":
    rostest.rosrun("glocal_system_tests", "lock_tester", Locks, sys.argv)
