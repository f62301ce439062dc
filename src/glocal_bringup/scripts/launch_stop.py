#!/usr/bin/python3
"""A pre-launch check that failed stops the roslaunch that runs it (a <param command=...> of
launch/benchmark.launch). Left alone, roslaunch goes on to print a red RLException that repeats
the whole command and the param's XML, burying the check's own line, which names the file, the
field and the value. Only a parent that is roslaunch itself is stopped (SIGTERM: at that point it
has loaded parameters only, and started no master and no node); under rostest or from a shell,
nothing is stopped and the check just fails.

  launch_stop.py COMMAND [ARG...]   run COMMAND; print what it prints; if it fails, stop the
                                    roslaunch that runs this and exit with COMMAND's code
"""
import os
import signal
import subprocess
import sys


def roslaunch_parent():
    """The pid of this process's parent when that is roslaunch (/usr/bin/roslaunch run by its
    interpreter, or directly), else None."""
    ppid = os.getppid()
    try:
        with open("/proc/%d/cmdline" % ppid, "rb") as f:
            cmdline = [t.decode(errors="replace") for t in f.read().split(b"\0") if t]
    except OSError:
        return None
    return ppid if any(os.path.basename(t) == "roslaunch" for t in cmdline[:2]) else None


def stop_roslaunch(who):
    """After a failed check: stop the roslaunch running it, if any, saying so."""
    pid = roslaunch_parent()
    if pid is None:
        return
    sys.stderr.write("%s: the launch stops here; no node was started\n" % who)
    sys.stderr.flush()
    os.kill(pid, signal.SIGTERM)


def main(argv):
    if not argv or argv[0] in ("-h", "--help"):
        sys.stdout.write(__doc__)
        return 0 if argv else 2
    r = subprocess.run(argv, stdout=subprocess.PIPE)
    sys.stdout.buffer.write(r.stdout)  # the param's value
    sys.stdout.flush()
    if r.returncode != 0:
        stop_roslaunch("glocal_check")
    return r.returncode


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
