#!/usr/bin/python3
"""The install space works on its own: a copy of the files git knows is configured anew (from a
clean environment: no devel space on any path), installed into a temporary prefix, and only
that prefix's setup.bash is sourced to run `roslaunch glocal_bringup benchmark.launch` (a whole
mission, with a failure), `rosrun glocal_planner glocal_plan` and `glocal_sim`. No installed text
file may name the source tree, and the run's environment names no folder of it.

usage: test_install_space.py   (JOBS=N for the build)

The copy, its build and devel folders lie in build-install/ of the clone, laid out as the clone
is: ccache (CMakeLists.txt, base_dir the clone) hashes the paths below the clone relative to the
compiler's working folder, and ws/build/src/<pkg> stands to ws/ as build/src/<pkg> to the clone,
so the copy compiles from the main build's objects (from a temporary folder outside the clone,
every file that includes a generated message header missed the cache).
"""
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.realpath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
from launch_util import Launch  # noqa: E402
from mutation import workspace  # noqa: E402  (the copy of the files git knows)

# A clean environment: what a user has before sourcing anything.
CLEAN_ENV = {"PATH": "/usr/bin:/bin", "HOME": os.environ.get("HOME", "/root"), "LANG": "C.UTF-8"}


def run(cmd, env, timeout=900, **kw):
    return subprocess.run(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                          timeout=timeout, **kw)


class InstallSpace(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="glocal_install_")
        cls.addClassCleanup(shutil.rmtree, cls.tmp, True)  # also when set-up fails (no tearDownClass then)
        cls.prefix = os.path.join(cls.tmp, "install")
        os.makedirs(os.path.join(ROOT, "build-install"), exist_ok=True)
        # Before the copy: the package crawl of the tests running meanwhile (rospack, roslaunch's
        # $(find)) searches the clone and would find every package twice.
        open(os.path.join(ROOT, "build-install", "CATKIN_IGNORE"), "w").close()
        cls.scratch = tempfile.mkdtemp(prefix="run_", dir=os.path.join(ROOT, "build-install"))
        cls.addClassCleanup(shutil.rmtree, cls.scratch, True)
        ws = os.path.join(cls.scratch, "ws")
        workspace.copy(ROOT, ws)
        configure = run(["cmake", "-S", ws, "-B", os.path.join(ws, "build"), "-DCMAKE_INSTALL_PREFIX=" + cls.prefix,
                         "-DCATKIN_DEVEL_PREFIX=" + os.path.join(ws, "devel"), "-DCATKIN_ENABLE_TESTING=OFF",
                         "-DPYTHON_EXECUTABLE=/usr/bin/python3", "-DGLOCAL_CCACHE_DIR=" + os.path.join(ROOT, ".ccache"),
                         "-DGLOCAL_CCACHE_BASEDIR=" + ROOT], CLEAN_ENV)
        assert configure.returncode == 0, configure.stdout[-3000:]
        jobs = os.environ.get("JOBS", str(os.cpu_count() or 2))
        install = run(["cmake", "--build", os.path.join(ws, "build"), "--target", "install", "--", "-j" + jobs],
                      CLEAN_ENV)
        assert install.returncode == 0, install.stdout[-3000:]
        cls.setup = os.path.join(cls.prefix, "setup.bash")

    def sourced(self, command):
        """bash -c 'source <install>/setup.bash; COMMAND' from the clean environment."""
        return run(["bash", "-c", "source %s >/dev/null && %s" % (self.setup, command)], CLEAN_ENV, timeout=300,
                   cwd=self.tmp)

    def test_the_environment_names_only_the_install_space(self):
        r = self.sourced("echo $CMAKE_PREFIX_PATH; echo $ROS_PACKAGE_PATH; rospack find glocal_bringup")
        self.assertEqual(r.returncode, 0, r.stdout)
        self.assertNotIn(ROOT, r.stdout)
        self.assertIn(os.path.join(self.prefix, "share", "glocal_bringup"), r.stdout.splitlines()[-1])

    def test_no_installed_text_file_names_the_source_tree(self):
        named = []
        for folder, _, files in os.walk(self.prefix):
            for name in files:
                path = os.path.join(folder, name)
                if os.path.islink(path):
                    named.append(path + " (a symbolic link)")
                    continue
                with open(path, "rb") as f:
                    data = f.read()
                if b"\0" not in data and ROOT.encode() in data:
                    named.append(os.path.relpath(path, self.prefix))
        self.assertEqual(named, [])

    def test_launch_files_configs_and_the_machines_launcher_are_installed(self):
        share = os.path.join(self.prefix, "share", "glocal_bringup")
        for f in ("launch/benchmark.launch", "launch/agents.launch", "launch/agent.launch", "launch/replay.launch",
                  "config/planner.yaml", "config/agent.yaml", "config/glocal.rviz", "config/missions/problem_1.yaml",
                  "scripts/machines_launch.py"):
            self.assertTrue(os.path.isfile(os.path.join(share, f)), f)

    def test_a_mission_runs_from_the_install_space(self):
        result = os.path.join(self.tmp, "result.yaml")
        launch = Launch(["glocal_bringup", "benchmark.launch"],
                        ["mission:=problem_1", "approach:=glocal", "failures:=1", "seed:=2", "result:=" + result],
                        setup=self.setup, base_env=CLEAN_ENV)
        r = launch.wait(240)
        self.assertEqual(r.returncode, 0, r.stdout[-3000:])
        self.assertNotIn(ROOT, r.stdout)  # no path of the source tree in the run's output
        with open(result) as f:
            res = yaml.safe_load(f)
        self.assertEqual(res["tasks"]["completed"], res["tasks"]["total"])
        self.assertEqual(len(res["failures"]), 1)

    def test_glocal_plan_and_glocal_sim_run_from_the_install_space(self):
        share = os.path.join(self.prefix, "share", "glocal_bringup")
        mission = os.path.join(share, "config", "missions", "problem_1.yaml")
        plan = os.path.join(self.tmp, "plan.yaml")
        r = self.sourced("rosrun glocal_planner glocal_plan %s --generations 50 -o %s" % (mission, plan))
        self.assertEqual(r.returncode, 0, r.stdout)
        with open(plan) as f:
            self.assertEqual(len(yaml.safe_load(f)["assignments"]), 10)
        r = self.sourced("rosrun glocal_sim glocal_sim %s --failures 1 -o %s/sim.yaml" % (mission, self.tmp))
        self.assertEqual(r.returncode, 0, r.stdout)
        self.assertIn("problem_1: makespan", r.stdout)

    def test_the_commands_are_on_the_path_once_sourced(self):
        bin_dir = os.path.join(self.prefix, "bin")
        for tool in ("glocal_plan", "glocal_check", "glocal_generate", "glocal_sim", "glocal_fuzz"):
            r = self.sourced("command -v %s && %s --help" % (tool, tool))
            self.assertEqual(r.returncode, 0, r.stdout)
            self.assertTrue(r.stdout.startswith(os.path.join(bin_dir, tool)), r.stdout)  # the install space's own
        # Found by its place in bin/ too (no CMAKE_PREFIX_PATH): the config of its own install space.
        mission = os.path.join(self.prefix, "share", "glocal_bringup", "config", "missions", "problem_1.yaml")
        r = self.sourced("env -u CMAKE_PREFIX_PATH glocal_sim %s --failures 1" % mission)
        self.assertEqual(r.returncode, 0, r.stdout)


if __name__ == "__main__":
    unittest.main()
