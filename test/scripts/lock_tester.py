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


class Locks(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("lock_tester")
        rospy.wait_for_service("lock_task", 20)
        rospy.wait_for_service("lock_planner", 20)

    def test_task_lock_exclusive(self):
        for task in ("task_0", "task_1", "task_2"):
            def call(i):
                return rospy.ServiceProxy("lock_task", LockTask)("agent_%d" % i, task, True)
            results = race(10, call)
            winners = [i for i, r in enumerate(results) if r.granted]
            self.assertEqual(len(winners), 1, "task %s: %s" % (task, winners))
            holder = "agent_%d" % winners[0]
            self.assertTrue(all(r.holder == holder for r in results))
            lock = rospy.ServiceProxy("lock_task", LockTask)
            other = "agent_%d" % ((winners[0] + 1) % 10)
            self.assertFalse(lock(other, task, False).granted)  # only the holder releases
            self.assertTrue(lock(holder, task, False).granted)
            self.assertTrue(lock(other, task, True).granted)

    def test_planner_lock_exclusive(self):
        def call(i):
            return rospy.ServiceProxy("lock_planner", LockPlanner)("agent_%d" % i, True)
        results = race(10, call)
        winners = [i for i, r in enumerate(results) if r.granted]
        self.assertEqual(len(winners), 1, winners)
        lock = rospy.ServiceProxy("lock_planner", LockPlanner)
        holder = "agent_%d" % winners[0]
        self.assertFalse(lock("agent_x", True).granted)
        self.assertEqual(lock("agent_x", True).holder, holder)
        self.assertTrue(lock(holder, False).granted)
        self.assertTrue(lock("agent_x", True).granted)


if __name__ == "__main__":
    rostest.rosrun("glocal_system_tests", "lock_tester", Locks, sys.argv)
