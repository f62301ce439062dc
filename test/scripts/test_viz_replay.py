#!/usr/bin/python3
"""The viz node from a bag: launch/replay.launch (rviz:=false) plays the committed run
(test/runs/fallback.bag, recorded with record:=true, so its topics have relative names) into the
viz node, and the last frame on `markers` must show the run's end as the result file of the same
run states it (test/runs/fallback_result.yaml): every task done, agent_1 failed.

usage: test_viz_replay.py LAUNCH_DIR
"""
import os
import re
import subprocess
import sys
import threading
import time
import unittest

import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "scripts"))
from launch_util import Launch  # noqa: E402

LAUNCH_DIR = sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, "..", "..", "launch")
RUNS = os.path.join(HERE, "..", "runs")
MISSION = os.path.abspath(os.path.join(HERE, "..", "missions", "fallback.yaml"))


class VizReplay(unittest.TestCase):
    def test_last_frame_shows_the_end_of_the_recorded_run(self):
        with open(os.path.join(RUNS, "fallback_result.yaml")) as f:
            result = yaml.safe_load(f)
        with open(MISSION) as f:
            agents = [a["name"] for a in yaml.safe_load(f)["agents"]]
        launch = Launch(os.path.join(LAUNCH_DIR, "replay.launch"),
                        ["bag:=" + os.path.abspath(os.path.join(RUNS, "fallback.bag")), "mission:=" + MISSION,
                         "rviz:=false", "playback_rate:=100"])
        frames = []
        try:
            os.environ.update({k: launch.env[k] for k in ("ROS_MASTER_URI", "ROS_IP")})
            import rospy
            from visualization_msgs.msg import MarkerArray
            rospy.init_node("viz_replay_tester", disable_signals=True)
            lock = threading.Lock()

            def on_markers(msg):
                with lock:
                    frames.append(msg)

            rospy.Subscriber("markers", MarkerArray, on_markers, queue_size=100)
            deadline = time.time() + 60
            while "Done." not in launch.output_so_far() and time.time() < deadline:
                time.sleep(0.1)  # rosbag play prints "Done." at the end of the bag
            self.assertIn("Done.", launch.output_so_far(), "the bag never finished playing")
            time.sleep(1.5)  # the last frame: at most 1 / viz/publish_rate_hz after the last message
        finally:
            try:
                launch.wait(0.1)
            except subprocess.TimeoutExpired:
                pass  # the viz node keeps running after the bag: ended here, as intended
        with lock:
            self.assertGreater(len(frames), 1, "no frames while the bag played")
            last = frames[-1]
        by_ns = {}
        for m in last.markers[1:]:
            by_ns.setdefault(m.ns, {})[m.id] = m
        status = by_ns["status"][0].text
        total = result["tasks"]["total"]
        self.assertIn("tick %d" % (result["makespan_ticks"] - 1), status)
        self.assertIn("%d/%d tasks done" % (total, total), status)
        failed = {agents[i] for i in by_ns.get("failed", {})}
        self.assertEqual(failed, {f["agent"] for f in result["failures"]})
        self.assertTrue(all(abs(m.color.a - 0.15) < 1e-6 for m in by_ns["tasks"].values()), "a task is not dimmed")
        self.assertTrue(re.search(r"FAILED \(injected\)", by_ns["agent_labels"][agents.index("agent_1")].text))


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2, warnings=False)  # see test_faults.py
