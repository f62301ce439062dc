"""Run launch/benchmark.launch on a private ROS master port (used by tools and tests)."""
import os
import shlex
import socket
import subprocess

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def roslaunch(launch_file, args, timeout):
    """roslaunch LAUNCH args... on its own master; returns CompletedProcess (text output).

    Raises subprocess.TimeoutExpired after `timeout` seconds (the whole process group is killed).
    """
    port = free_port()
    env = dict(os.environ, ROS_MASTER_URI="http://127.0.0.1:%d" % port)
    env["PATH"] = "/usr/bin:" + env.get("PATH", "")  # Debian's python3 sees the ROS modules
    env.pop("ROS_HOSTNAME", None)
    env.setdefault("ROS_IP", "127.0.0.1")
    # The workspace's environment (package paths, message modules), whatever the caller sourced.
    launch = " ".join(shlex.quote(x) for x in ["roslaunch", "-p", str(port), "--screen", launch_file] + list(args))
    cmd = ["bash", "-c", "source %s >/dev/null && exec %s" % (shlex.quote(os.path.join(ROOT, "devel", "setup.bash")), launch)]
    proc = subprocess.Popen(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            stdin=subprocess.DEVNULL, start_new_session=True)
    try:
        out, err = proc.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, 9)
        out, err = proc.communicate()  # what it printed before it was killed, for the caller's log
        raise subprocess.TimeoutExpired(cmd, timeout, output=out, stderr=err)
    return subprocess.CompletedProcess(cmd, proc.returncode, out, err)
