#!/usr/bin/python3
"""One mission split across two machines gives the result file of the same run on one machine.

The two "machines" are two network namespaces of this host, joined by a veth pair. roslaunch runs
in the first (master, planner, clock, environment, relay, agents 0-4) and starts agents 5-9 in
the second over ssh, as benchmark.launch machines:=FILE says: an sshd from Debian's
openssh-server listens in the second namespace, with a host key, a client key and a HOME for
roslaunch (known_hosts, ~/.ssh/config) made for this test alone. The single-machine run of the
same seed runs in the first namespace too. Exit 77 (ctest: skipped) where network namespaces,
sshd or paramiko are missing, with the reason.

Everything this test starts lives in its two namespaces; it ends them (and every process in
them, found by `ip netns pids`) and nothing else.
"""
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time
import unittest

import yaml

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
DEVEL = os.environ.get("GLOCAL_DEVEL") or os.path.join(ROOT, "devel")
LAUNCH = os.path.join(ROOT, "launch", "benchmark.launch")
SKIP = 77
TAG = "glm%d" % (os.getpid() % 100000)
NS_BASE, NS_FIELD = TAG + "a", TAG + "b"
SUBNET = "10.%d.%d" % (200 + os.getpid() % 50, os.getpid() % 250)
IP_BASE, IP_FIELD = SUBNET + ".1", SUBNET + ".2"
PORT = 11311  # the namespace's own port space: nothing else listens there
REMOTE = ["agent_%d" % i for i in range(5, 10)]
RUN_ARGS = ["mission:=problem_1", "approach:=glocal", "failures:=2", "seed:=4"]


def sh(*cmd, check=True):
    return subprocess.run(list(cmd), check=check, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)


def why_not_available():
    if os.geteuid() != 0:
        return "not root: creating network namespaces needs CAP_SYS_ADMIN and CAP_NET_ADMIN"
    for tool in ("/usr/sbin/sshd", "/usr/bin/ssh-keygen"):
        if not os.path.exists(tool):
            return "%s missing (Debian package openssh-server / openssh-client; scripts/setup.sh installs them)" % tool
    try:
        import paramiko  # noqa: F401  (roslaunch's ssh client)
    except ImportError:
        return "python3-paramiko missing (roslaunch needs it to start nodes on other machines)"
    probe = TAG + "p"
    r = sh("ip", "netns", "add", probe, check=False)
    if r.returncode != 0:
        return "network namespaces not available here: ip netns add: " + r.stdout.strip()
    sh("ip", "netns", "delete", probe, check=False)
    return None


def netns_pids(ns):
    r = sh("ip", "netns", "pids", ns, check=False)
    return [int(p) for p in r.stdout.split()] if r.returncode == 0 else []


def node_names(pids):
    names = set()
    for pid in pids:
        try:
            with open("/proc/%d/cmdline" % pid, "rb") as f:
                for arg in f.read().split(b"\0"):
                    if arg.startswith(b"__name:="):
                        names.add(arg[len(b"__name:="):].decode())
        except OSError:
            continue
    return names


class MultiMachine(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="glocal_multi_machine_")
        cls.sshd = None
        try:
            cls.set_up()
        except BaseException:
            cls.tearDownClass()  # unittest skips it when set-up fails: nothing may be left behind
            raise

    @classmethod
    def set_up(cls):
        sh("ip", "netns", "add", NS_BASE)
        sh("ip", "netns", "add", NS_FIELD)
        veth_a, veth_b = TAG + "va", TAG + "vb"
        sh("ip", "link", "add", veth_a, "netns", NS_BASE, "type", "veth", "peer", "name", veth_b, "netns", NS_FIELD)
        for ns, veth, ip in ((NS_BASE, veth_a, IP_BASE), (NS_FIELD, veth_b, IP_FIELD)):
            sh("ip", "-n", ns, "link", "set", "lo", "up")
            sh("ip", "-n", ns, "addr", "add", ip + "/24", "dev", veth)
            sh("ip", "-n", ns, "link", "set", veth, "up")
        # ssh: a host key and a client key of this test's own; roslaunch's HOME knows both.
        t = cls.tmp
        sh("ssh-keygen", "-q", "-t", "ed25519", "-N", "", "-f", os.path.join(t, "host_key"))
        sh("ssh-keygen", "-q", "-t", "ed25519", "-N", "", "-f", os.path.join(t, "client_key"))
        shutil.copy(os.path.join(t, "client_key.pub"), os.path.join(t, "authorized_keys"))
        with open(os.path.join(t, "sshd_config"), "w") as f:
            f.write("ListenAddress %s\nPort 22\nHostKey %s\nAuthorizedKeysFile %s\nPermitRootLogin prohibit-password\n"
                    "PasswordAuthentication no\nKbdInteractiveAuthentication no\nUsePAM no\nStrictModes no\n"
                    "PidFile %s\nLogLevel ERROR\n" % (IP_FIELD, os.path.join(t, "host_key"),
                                                     os.path.join(t, "authorized_keys"), os.path.join(t, "sshd.pid")))
        home = os.path.join(t, "home")
        os.makedirs(os.path.join(home, ".ssh"))
        with open(os.path.join(t, "host_key.pub")) as f:
            host_pub = " ".join(f.read().split()[:2])
        with open(os.path.join(home, ".ssh", "known_hosts"), "w") as f:
            f.write("%s %s\n" % (IP_FIELD, host_pub))
        with open(os.path.join(home, ".ssh", "config"), "w") as f:
            f.write("Host %s\n  User root\n  IdentityFile %s\n" % (IP_FIELD, os.path.join(t, "client_key")))
        os.makedirs("/run/sshd", exist_ok=True)  # sshd's privilege separation directory
        cls.sshd = subprocess.Popen(["ip", "netns", "exec", NS_FIELD, "/usr/sbin/sshd", "-D", "-e", "-f",
                                     os.path.join(t, "sshd_config")], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                    text=True)
        deadline = time.time() + 10
        while time.time() < deadline:
            probe = sh("ip", "netns", "exec", NS_BASE, "bash", "-c", "exec 3<>/dev/tcp/%s/22" % IP_FIELD, check=False)
            if probe.returncode == 0:
                break
            time.sleep(0.1)  # waiting for sshd to listen (test set-up only)
        else:
            raise RuntimeError("sshd in %s never listened on %s:22" % (NS_FIELD, IP_FIELD))
        with open(os.path.join(t, "machines.yaml"), "w") as f:
            yaml.safe_dump({"machines": [{"name": "field", "address": IP_FIELD, "user": "root", "agents": REMOTE}]}, f)

    @classmethod
    def tearDownClass(cls):
        for ns in (NS_FIELD, NS_BASE):
            for _ in range(50):
                pids = netns_pids(ns)
                if not pids:
                    break
                for pid in pids:
                    try:
                        os.kill(pid, signal.SIGKILL)
                    except OSError:
                        pass
                time.sleep(0.1)
            sh("ip", "netns", "delete", ns, check=False)  # takes the veth pair with it
        if cls.sshd:
            cls.sshd.wait(timeout=10)
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def launch(self, name, extra):
        """roslaunch in the base namespace; returns (result dict, nodes seen in the field namespace)."""
        result = os.path.join(self.tmp, name + ".yaml")
        env = dict(os.environ, HOME=os.path.join(self.tmp, "home"), ROS_IP=IP_BASE,
                   ROS_MASTER_URI="http://%s:%d" % (IP_BASE, PORT), PATH="/usr/bin:" + os.environ.get("PATH", ""))
        env.pop("ROS_HOSTNAME", None)
        cmd = "source %s >/dev/null && exec roslaunch -p %d %s %s" % (
            os.path.join(DEVEL, "setup.bash"), PORT, LAUNCH, " ".join(RUN_ARGS + extra + ["result:=" + result]))
        seen = set()
        done = threading.Event()

        def watch_field():
            while not done.is_set():
                seen.update(node_names(netns_pids(NS_FIELD)))
                done.wait(0.2)

        watcher = threading.Thread(target=watch_field)
        watcher.start()
        try:
            run = subprocess.run(["ip", "netns", "exec", NS_BASE, "bash", "-c", cmd], env=env, stdout=subprocess.PIPE,
                                 stderr=subprocess.STDOUT, text=True, timeout=240)
        finally:
            done.set()
            watcher.join()
        self.assertEqual(run.returncode, 0, run.stdout[-3000:])
        self.assertTrue(os.path.exists(result), "no result file: " + run.stdout[-3000:])
        with open(result) as f:
            doc = yaml.safe_load(f)
        doc.pop("wall_time_s")
        return doc, seen, run.stdout

    def test_split_run_equals_single_machine_run(self):
        split, on_field, out = self.launch("split", ["machines:=" + os.path.join(self.tmp, "machines.yaml")])
        self.assertIn("remote[%s-0]: ssh connection created" % IP_FIELD, out)
        self.assertEqual(sorted(n for n in on_field if n.startswith("agent_")), sorted(a + "_node" for a in REMOTE),
                         "the agents in the second namespace")
        # roslaunch does not wait for the remote nodes to exit: let them go before the next run.
        deadline = time.time() + 30
        while time.time() < deadline and any(n.startswith("agent_") for n in node_names(netns_pids(NS_FIELD))):
            time.sleep(0.2)  # waiting for the remote agents to exit (test only)
        single, on_field_single, _ = self.launch("single", [])
        self.assertFalse(on_field_single, "the single-machine run started nodes in the second namespace")
        self.assertEqual(len(split["failures"]), 2)
        self.assertEqual(split, single)


if __name__ == "__main__":
    reason = why_not_available()
    if reason:
        print("SKIP: " + reason)
        sys.exit(SKIP)
    unittest.main(argv=sys.argv[:1], verbosity=2)
