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
# The devel space whose nodes a run starts: GLOCAL_DEVEL (e.g. a sanitizer build's, scripts/
# sanitize.sh), else the workspace's devel/.
DEVEL = os.environ.get("GLOCAL_DEVEL") or os.path.join(ROOT, "devel")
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


def kill_run(run_id, within_s=5.0):
    """SIGKILL every process of the run, again until none is left: a roslaunch still alive while
    its nodes die respawns the planner (respawn="true"), and the new one must go too."""
    deadline = time.time() + within_s
    while True:
        pids = run_processes(run_id)
        for pid in pids:
            try:
                os.kill(pid, signal.SIGKILL)
            except OSError:
                pass
        if not pids or time.time() > deadline:
            return
        time.sleep(0.05)  # let the kernel reap them (and roslaunch, if alive, respawn) before looking again


class Launch:
    """One roslaunch of LAUNCH on a private master, started at once; wait() ends it.

    Whatever happens, no process of the run outlives wait(): a timed-out roslaunch gets SIGINT
    (it then stops its nodes and master), and anything left after that, or after a roslaunch that
    died on its own, is killed. The output goes through a file, not a pipe, so a leftover process
    holding it can never make the caller wait. run_id (default: a fresh one) tags every process
    of the run (run_processes, node_pid). launch_file may be a list ([package, file]); setup is the
    setup.bash sourced first (default: DEVEL's) and base_env the environment it starts from
    (default: this process's).
    """

    def __init__(self, launch_file, args, run_id=None, setup=None, base_env=None):
        self.port = free_port()
        self.run_id = run_id or uuid.uuid4().hex
        self.env = dict(os.environ if base_env is None else base_env,
                        ROS_MASTER_URI="http://127.0.0.1:%d" % self.port, GLOCAL_RUN_ID=self.run_id)
        self.env["PATH"] = "/usr/bin:" + self.env.get("PATH", "")  # Debian's python3 sees the ROS modules
        self.env.pop("ROS_HOSTNAME", None)
        self.env.setdefault("ROS_IP", "127.0.0.1")
        # The workspace's environment (package paths, message modules), whatever the caller sourced.
        # --skip-log-check: roslaunch would first measure ~/.ros/log (du of every earlier run's
        # logs), a third of a second here and growing with every run; `rosclean` is the tool for that.
        files = [launch_file] if isinstance(launch_file, str) else list(launch_file)
        launch = " ".join(shlex.quote(x) for x in ["roslaunch", "-p", str(self.port), "--screen", "--skip-log-check"]
                          + files + list(args))
        setup = setup or os.path.join(DEVEL, "setup.bash")
        self.cmd = ["bash", "-c", "source %s >/dev/null && exec %s" % (shlex.quote(setup), launch)]
        self.log = tempfile.TemporaryFile(mode="w+", prefix="glocal_launch_")
        self.proc = subprocess.Popen(self.cmd, env=self.env, stdout=self.log, stderr=subprocess.STDOUT, text=True,
                                     stdin=subprocess.DEVNULL, start_new_session=True)

    def output_so_far(self):
        """The run's output up to now (read through a descriptor of its own: the log's offset
        stays where the run writes)."""
        try:
            with open("/proc/self/fd/%d" % self.log.fileno(), errors="replace") as f:
                return f.read()
        except (OSError, ValueError):  # closed: the run is over
            return ""

    def node_pid(self, node_name):
        """PID of this run's node NODE_NAME (its __name), or None."""
        marker = ("__name:=%s" % node_name).encode()
        for pid in run_processes(self.run_id):
            try:
                with open("/proc/%d/cmdline" % pid, "rb") as f:
                    if marker in f.read().split(b"\0"):
                        return pid
            except OSError:
                continue
        return None

    def wait(self, timeout):
        """Returns CompletedProcess (output in .stdout); raises TimeoutExpired after `timeout` s."""
        timed_out = False
        try:
            self.proc.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            timed_out = True
            os.killpg(self.proc.pid, signal.SIGINT)
            deadline = time.time() + SHUTDOWN_GRACE_S
            while self.proc.poll() is None and time.time() < deadline:
                time.sleep(0.1)
        finally:
            if self.proc.poll() is None:
                os.killpg(self.proc.pid, signal.SIGKILL)
            self.proc.wait()
            kill_run(self.run_id)
        self.log.seek(0)
        out = self.log.read()
        self.log.close()
        if timed_out:
            raise subprocess.TimeoutExpired(self.cmd, timeout, output=out, stderr="")
        return subprocess.CompletedProcess(self.cmd, self.proc.returncode, out, "")


def roslaunch(launch_file, args, timeout, run_id=None):
    """roslaunch LAUNCH args... on its own master; returns CompletedProcess (output in .stdout).

    Raises subprocess.TimeoutExpired after `timeout` seconds, with the output so far; no process
    of the run outlives this call (Launch.wait).
    """
    return Launch(launch_file, args, run_id).wait(timeout)
