#!/usr/bin/python3
"""The ROS-free cores (docs/design.md, "ROS-free cores"), checked on what was built and on the
sources: glocal_sim, glocal_plan, glocal_check, glocal_generate and every core library load no
ROS library (ldd: the whole tree of shared libraries, not only the direct ones), and no source
file of a core includes a ROS header; only the node files, named below, may.

usage: test_ros_free.py DEVEL_LIB_DIR
"""
import glob
import os
import re
import subprocess
import sys
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.realpath(os.path.join(HERE, "..", ".."))
LIB = sys.argv.pop(1) if len(sys.argv) > 1 else os.path.join(ROOT, "devel", "lib")

ROS_LIBRARY = re.compile(r"lib(roscpp|rosconsole|roslib|rostime|cpp_common|xmlrpcpp|roscpp_serialization|"
                         r"glocal_ros|glocal_msgs)\b")
TOOLS = ["glocal_sim/glocal_sim", "glocal_planner/glocal_plan", "glocal_planner/glocal_check",
         "glocal_core/glocal_generate", "glocal_planner/glocal_fuzz"]
CORES = ["libglocal_core.so", "libglocal_agent.so", "libglocal_environment.so", "libglocal_planner.so",
         "libglocal_clock.so", "libglocal_viz.so", "libglocal_sim_core.so"]
# The ROS side: each node's wrapper and main, and the glocal_ros package (shared ROS helpers).
NODE_FILE = re.compile(r"(_node(_\w+)?|_main|_messages)\.(cpp|h)$")  # node side: wrappers, mains, msg conversions
ROS_INCLUDE = re.compile(r'^\s*#\s*include\s*[<"](ros/|glocal_msgs/|glocal_ros/|rosgraph_msgs/|visualization_msgs/|'
                         r'geometry_msgs/|std_msgs/)', re.M)


def ros_libraries(path):
    out = subprocess.run(["ldd", path], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, check=True).stdout
    return sorted({m.group(0) for m in ROS_LIBRARY.finditer(out)})


class RosFree(unittest.TestCase):
    def test_the_tools_load_no_ros_library(self):
        for tool in TOOLS:
            path = os.path.join(LIB, tool)
            self.assertTrue(os.path.isfile(path), path)
            self.assertEqual(ros_libraries(path), [], tool)

    def test_the_core_libraries_load_no_ros_library(self):
        for core in CORES:
            path = os.path.join(LIB, core)
            self.assertTrue(os.path.isfile(path), path)
            self.assertEqual(ros_libraries(path), [], core)

    def test_a_node_does_load_roscpp(self):  # the check can tell
        self.assertIn("libroscpp", ros_libraries(os.path.join(LIB, "glocal_agent", "agent_node")))

    def test_no_core_source_includes_a_ros_header(self):
        offending = []
        for path in sorted(glob.glob(os.path.join(ROOT, "src", "*", "src", "*.cpp")) +
                           glob.glob(os.path.join(ROOT, "src", "*", "include", "*", "*.h"))):
            rel = os.path.relpath(path, ROOT)
            if rel.startswith("src/glocal_ros/") or NODE_FILE.search(rel):
                continue
            with open(path) as f:
                if ROS_INCLUDE.search(f.read()):
                    offending.append(rel)
        self.assertEqual(offending, [])


if __name__ == "__main__":
    unittest.main()
