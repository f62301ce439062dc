#!/usr/bin/python3
"""A run never outlives its launcher: a timed-out run and a run whose roslaunch dies leave no
process behind (master, rosout, nodes) and return at once. roslaunch gives the master and every
node a session of their own, so killing its process group alone used to leave them running, and
their inherited output pipe then kept the runner waiting forever."""
import os
import signal
import subprocess
import sys
import threading
import time
import unittest
import uuid

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
from launch_util import SHUTDOWN_GRACE_S, roslaunch, run_processes  # noqa: E402

LAUNCH = sys.argv[1] if len(sys.argv) > 1 else "launch/benchmark.launch"
# A long mission (150 tasks, 3 failures, paced at 50 ticks/s: about 20 s), so it is still running
# when the test cuts it short (unpaced, an idle machine finished it within the 4 s timeout).
ARGS = ["mission:=problem_3", "approach:=planner", "failures:=3", "seed:=5", "rate:=50"]


def command_line(pid):
    try:
        with open("/proc/%d/cmdline" % pid, "rb") as f:
            return f.read().replace(b"\0", b" ").decode(errors="replace")
    except OSError:
        return ""


class LaunchCleanup(unittest.TestCase):
    def test_timeout_leaves_nothing_behind(self):
        run_id = uuid.uuid4().hex
        started = time.time()
        with self.assertRaises(subprocess.TimeoutExpired) as caught:
            roslaunch(LAUNCH, ARGS, timeout=4, run_id=run_id)
        self.assertLess(time.time() - started, 4 + SHUTDOWN_GRACE_S + 5)
        self.assertIn("roslaunch", caught.exception.output or "")  # the output so far is kept
        self.assertEqual(run_processes(run_id), [])

    def test_a_dead_roslaunch_leaves_nothing_behind(self):
        run_id = uuid.uuid4().hex
        killed = []

        def kill_roslaunch():
            # Once the master and nodes are up, kill roslaunch alone, as a crash would.
            deadline = time.time() + 30
            while time.time() < deadline and not killed:
                pids = run_processes(run_id)
                if any("rosmaster" in command_line(p) for p in pids) and len(pids) >= 4:
                    for p in pids:
                        if "bin/roslaunch" in command_line(p):
                            os.kill(p, signal.SIGKILL)
                            killed.append(time.time())
                time.sleep(0.2)

        killer = threading.Thread(target=kill_roslaunch)
        killer.start()
        r = roslaunch(LAUNCH, ARGS, timeout=120, run_id=run_id)
        returned = time.time()
        killer.join()
        self.assertTrue(killed, "roslaunch never came up")
        self.assertNotEqual(r.returncode, 0)
        self.assertLess(returned - killed[0], 10)  # no waiting on the orphans' output
        self.assertEqual(run_processes(run_id), [])


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
