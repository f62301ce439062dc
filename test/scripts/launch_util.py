"""Run launch/benchmark.launch on a private master port (tests and tools)."""
import os
import socket
import subprocess


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def roslaunch(launch_file, args, timeout):
    """roslaunch LAUNCH args... on its own master; returns CompletedProcess (text output)."""
    port = free_port()
    env = dict(os.environ, ROS_MASTER_URI="http://127.0.0.1:%d" % port)
    env["PATH"] = "/usr/bin:" + env.get("PATH", "")
    env.pop("ROS_HOSTNAME", None)
    env.setdefault("ROS_IP", "127.0.0.1")
    cmd = ["roslaunch", "-p", str(port), "--screen", launch_file] + list(args)
    return subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=timeout, stdin=subprocess.DEVNULL)
