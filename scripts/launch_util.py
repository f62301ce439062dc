"""Run launch/benchmark.launch on a private ROS master port (used by tools and tests)."""
import os
import shlex
import signal
import socket
import subprocess
import tempfile
import time
import uuid

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
# Grace period for roslaunch to shut its nodes and master down after SIGINT, as on Ctrl-C [s].
SHUTDOWN_GRACE_S = 15.0


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def run_processes(run_id):
    """PIDs of the processes started for one run: each inherited GLOCAL_RUN_ID=run_id.

    roslaunch puts the master and every node in a session of its own, so neither its process
    group nor its process tree (once roslaunch itself has died) finds them; their environment does.
    """
    marker = ("GLOCAL_RUN_ID=%s" % run_id).encode()
    pids = []
    for entry in os.listdir("/proc"):
        if not entry.isdigit() or int(entry) == os.getpid():
            continue
        try:
            with open("/proc/%s/environ" % entry, "rb") as f:
                if marker in f.read().split(b"\0"):
                    pids.append(int(entry))
        except OSError:  # gone meanwhile, or not ours to read
            continue
    return pids


def kill_run(run_id):
    for pid in run_processes(run_id):
        try:
            os.kill(pid, signal.SIGKILL)
        except OSError:
            pass


def roslaunch(launch_file, args, timeout, run_id=None):
    """roslaunch LAUNCH args... on its own master; returns CompletedProcess (output in .stdout).

    Raises subprocess.TimeoutExpired after `timeout` seconds, with the output so far. Whatever
    happens, no process of the run outlives this call: a timed-out roslaunch gets SIGINT (it then
    stops its nodes and master), and anything left after that, or after a roslaunch that died on
    its own, is killed. The output goes through a file, not a pipe, so a leftover process holding
    it can never make the caller wait. run_id (default: a fresh one) tags every process of the run.
    """
    port = free_port()
    run_id = run_id or uuid.uuid4().hex
    env = dict(os.environ, ROS_MASTER_URI="http://127.0.0.1:%d" % port, GLOCAL_RUN_ID=run_id)
    env["PATH"] = "/usr/bin:" + env.get("PATH", "")  # Debian's python3 sees the ROS modules
    env.pop("ROS_HOSTNAME", None)
    env.setdefault("ROS_IP", "127.0.0.1")
    # The workspace's environment (package paths, message modules), whatever the caller sourced.
    launch = " ".join(shlex.quote(x) for x in ["roslaunch", "-p", str(port), "--screen", launch_file] + list(args))
    cmd = ["bash", "-c", "source %s >/dev/null && exec %s" % (shlex.quote(os.path.join(ROOT, "devel", "setup.bash")), launch)]
    with tempfile.TemporaryFile(mode="w+", prefix="glocal_launch_") as log:
        proc = subprocess.Popen(cmd, env=env, stdout=log, stderr=subprocess.STDOUT, text=True,
                                stdin=subprocess.DEVNULL, start_new_session=True)
        timed_out = False
        try:
            proc.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            timed_out = True
            os.killpg(proc.pid, signal.SIGINT)
            deadline = time.time() + SHUTDOWN_GRACE_S
            while proc.poll() is None and time.time() < deadline:
                time.sleep(0.1)
        finally:
            if proc.poll() is None:
                os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
            kill_run(run_id)
        log.seek(0)
        out = log.read()
    if timed_out:
        raise subprocess.TimeoutExpired(cmd, timeout, output=out, stderr="")
    return subprocess.CompletedProcess(cmd, proc.returncode, out, "")
