#!/usr/bin/python3
"""docs/your-own-mission.md, run exactly as written: its one bash block, from the repository root,
with OUT set to a temporary folder and ROS_MASTER_URI to a free port (roslaunch starts its master
there). Each step must succeed, and the files it promises must be there and agree: the ROS run's
result equals glocal_sim's apart from the wall time, with 2 failures and every task done.
"""
import os
import re
import subprocess
import sys
import tempfile
import unittest

import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.realpath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
from launch_util import free_port, kill_run  # noqa: E402


def without_wall_time(path):
    with open(path) as f:
        data = yaml.safe_load(f)
    data.pop("wall_time_s", None)
    return data


class YourOwnMission(unittest.TestCase):
    def test_the_page_runs_as_written(self):
        with open(os.path.join(ROOT, "docs", "your-own-mission.md")) as f:
            blocks = re.findall(r"```bash\n(.*?)```", f.read(), re.S)
        self.assertEqual(len(blocks), 1, "the page must hold exactly one bash block")
        with tempfile.TemporaryDirectory() as out:
            run_id = "your_own_mission_%d" % os.getpid()
            env = dict(os.environ, OUT=out, ROS_MASTER_URI="http://127.0.0.1:%d" % free_port(), ROS_IP="127.0.0.1",
                       GLOCAL_RUN_ID=run_id, PATH="/usr/bin:" + os.environ.get("PATH", ""))
            env.pop("ROS_HOSTNAME", None)
            try:
                r = subprocess.run(["bash", "-e", "-c", blocks[0]], cwd=ROOT, env=env, stdout=subprocess.PIPE,
                                   stderr=subprocess.STDOUT, text=True, timeout=300)
            finally:
                kill_run(run_id)  # whatever of the run outlived it
            self.assertEqual(r.returncode, 0, r.stdout[-4000:])
            for name in ("my_mission.yaml", "my_run.bag", "my_result.yaml", "my_timeline.png", "my_sim.yaml"):
                self.assertTrue(os.path.getsize(os.path.join(out, name)) > 0, name)
            ros, sim = without_wall_time(os.path.join(out, "my_result.yaml")), without_wall_time(os.path.join(out, "my_sim.yaml"))
            self.assertEqual(len(ros["failures"]), 2)
            self.assertEqual(ros["tasks"]["completed"], ros["tasks"]["total"])
            self.assertEqual(ros, sim)
            self.assertIn("my_mission", r.stdout)  # the bag summary names its mission


if __name__ == "__main__":
    unittest.main()
