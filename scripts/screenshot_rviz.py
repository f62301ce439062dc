#!/usr/bin/python3
"""RViz's view of a mission just after a failure, taken headless (docs/running.md, "Watching a mission".

  scripts/screenshot_rviz.py -o docs/images/rviz_problem_3.png [--mission problem_3]
                             [--approach glocal] [--failures 3] [--seed 1] [--bag RUN.bag]

1. Runs the mission with record:=true on a private master (or takes --bag, recorded so).
2. Cuts the bag in the negotiations of the first failure (after the help requests and their
   replies, before the outcomes), so the frame shows the failed agent, the tasks being
   negotiated and an arrow from each negotiator to each capable helper.
3. Plays the cut bag through launch/replay.launch (viz node + RViz with config/glocal.rviz) on a
   virtual display (Xvfb, software OpenGL) and grabs the screen when the bag has ended.

Exit codes: 0 written; 1 the run, RViz or Xvfb failed (the log says which); 2 bad arguments.
"""
import argparse
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from launch_util import ROOT, Launch  # noqa: E402

TOPICS = ["/world_state", "/help_request", "/willingness_reply", "/task_allocation", "/failure", "/plan", "/tick",
          "/map", "/tf"] + ["/agent_%d/route" % i for i in range(10)]
SCREEN = (1280, 960)


def record_run(d, a):
    bag = os.path.join(d, "run.bag")
    args = ["mission:=" + a.mission, "approach:=" + a.approach, "failures:=%d" % a.failures, "seed:=%d" % a.seed,
            "record:=true", "bag:=" + bag, "result:=" + os.path.join(d, "result.yaml")]
    print("screenshot: running %s (%s, %d failures, seed %d) with record:=true" % (a.mission, a.approach, a.failures,
                                                                                  a.seed), flush=True)
    r = Launch(os.path.join(ROOT, "launch", "benchmark.launch"), args).wait(600)
    if not os.path.exists(bag):
        sys.exit("screenshot: the run left no bag\n" + r.stdout[-3000:])
    return bag


def cut_bag(src, dst):
    """The run up to the negotiations of the first failure that has any, stopped before their
    outcomes: everything stamped before them, then the world state of the failure's tick, its
    help requests and its replies, in that order. (A bag stamps a tick's messages with the same
    simulated second and replays those in any order; the cut writes them a microsecond apart.)"""
    import rosbag
    import rospy
    with rosbag.Bag(src) as bag:
        # record:=true stores the topics by their relative names; replay.launch plays absolute ones.
        msgs = [("/" + t.lstrip("/"), m, s) for t, m, s in bag.read_messages(topics=TOPICS + [t[1:] for t in TOPICS])]
    for failure in (m for t, m, _ in msgs if t == "/failure"):
        asks = [(t, m, s) for t, m, s in msgs if t == "/help_request" and m.tick == failure.tick]
        if asks:
            break
    else:
        sys.exit("screenshot: no failure followed by help requests in the bag (approach planner? use glocal)")
    stamp = min(s for _, _, s in asks)
    before = [(t, m, s) for t, m, s in msgs if s < stamp]
    world = [(t, m, s) for t, m, s in msgs if t == "/world_state" and s >= stamp and m.tick == failure.tick]
    world += [(t, m, s) for t, m, s in msgs if t == "/failure" and s >= stamp and m.tick == failure.tick]  # its cause
    replies = [(t, m, s) for t, m, s in msgs if t == "/willingness_reply" and m.tick == failure.tick]
    # A grid map is published once, at the start, before RViz is up: it goes again at the end.
    maps = [(t, m, s) for t, m, s in msgs if t == "/map"][-1:]
    with rosbag.Bag(dst, "w") as out:
        for t, m, s in before:
            out.write(t, m, s)
        for k, (t, m, _) in enumerate(world + asks + replies + maps):
            out.write(t, m, stamp + rospy.Duration(0, 1000 * (k + 1)))
    print("screenshot: bag cut in the negotiations of %s's failure at tick %d: %d help requests, %d replies" % (
        failure.agent, failure.tick, len(asks), len(replies)), flush=True)


def view_for(mission_arg, d):
    """A copy of config/glocal.rviz looking at the whole grid map of a mission that has one (the
    stored view frames the 1000 m square of the paper's missions), or None."""
    import yaml
    path = mission_arg if mission_arg.endswith(".yaml") else os.path.join(ROOT, "config", "missions", mission_arg + ".yaml")
    with open(path) as f:
        mission = yaml.safe_load(f)
    entry = mission.get("map")
    if not entry or entry.get("format", "movingai") != "movingai":
        return None
    with open(os.path.join(os.path.dirname(path), entry["file"])) as f:
        lines = f.read().splitlines()
    rows, cols = int(lines[1].split()[1]), int(lines[2].split()[1])
    cell = float(entry["cell_size"])
    x0, y0 = [float(v) for v in entry.get("origin", [0, 0])]
    w, h = cols * cell, rows * cell
    scale = 0.74 * 1000.0 / max(w, h * 4.0 / 3.0)  # the stored view: 740 px for 1000 m
    with open(os.path.join(ROOT, "config", "glocal.rviz")) as f:
        text = f.read()
    text = text.replace("      Scale: 0.74\n", "      Scale: %g\n" % scale)
    text = text.replace("      X: 500\n      Y: 570\n", "      X: %g\n      Y: %g\n" % (x0 + w / 2, y0 + h / 2))
    out = os.path.join(d, "view.rviz")
    with open(out, "w") as f:
        f.write(text)
    return out


def free_display():
    for n in range(90, 200):
        if not os.path.exists("/tmp/.X%d-lock" % n) and not os.path.exists("/tmp/.X11-unix/X%d" % n):
            return n
    sys.exit("screenshot: no free X display number")


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0], epilog=__doc__.split("\n\n", 1)[1],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("-o", "--output", required=True, help="PNG file to write")
    p.add_argument("--mission", default="problem_3")
    p.add_argument("--approach", default="glocal", help="glocal | adaptive | agents (a help request must follow the failure)")
    p.add_argument("--failures", type=int, default=3)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--bag", help="a bag recorded with record:=true instead of a new run")
    p.add_argument("--playback-rate", type=float, default=40.0,
                   help="rosbag play's rate: bag time is the run's simulated time, 1 s per tick (default 40)")
    p.add_argument("--settle", type=float, default=10.0, help="seconds RViz gets to draw once the bag ended (default 10)")
    a = p.parse_args(argv)
    for tool in ("Xvfb", "rviz"):
        if not shutil.which(tool, path="/usr/bin:" + os.environ.get("PATH", "")):
            print("screenshot: %s is not installed (scripts/setup.sh installs it)" % tool, file=sys.stderr)
            return 1
    from PIL import ImageGrab
    with tempfile.TemporaryDirectory(prefix="glocal_shot_") as d:
        bag = a.bag or record_run(d, a)
        cut = os.path.join(d, "cut.bag")
        cut_bag(bag, cut)
        display = ":%d" % free_display()
        xvfb = subprocess.Popen(["Xvfb", display, "-screen", "0", "%dx%dx24" % SCREEN, "-nolisten", "tcp"],
                                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
        try:
            time.sleep(1.0)
            if xvfb.poll() is not None:
                print("screenshot: Xvfb did not start on %s" % display, file=sys.stderr)
                return 1
            os.environ.update(DISPLAY=display, LIBGL_ALWAYS_SOFTWARE="1")
            view = view_for(a.mission, d)
            launch = Launch(os.path.join(ROOT, "launch", "replay.launch"),
                            ["bag:=" + cut, "mission:=" + a.mission, "rviz:=true",
                             "playback_rate:=%g" % a.playback_rate] + (["rviz_config:=" + view] if view else []))
            deadline = time.time() + 120
            while "Done." not in launch.output_so_far() and time.time() < deadline:
                time.sleep(0.2)  # rosbag play prints "Done." at the end of the bag
            played = "Done." in launch.output_so_far()
            time.sleep(a.settle)
            shot = ImageGrab.grab(xdisplay=display)
            try:
                launch.wait(0.1)
            except subprocess.TimeoutExpired:
                pass  # RViz stays up until told: the launch is ended, as intended
            if not played:
                print("screenshot: the bag never finished playing", file=sys.stderr)
                return 1
        finally:
            os.killpg(xvfb.pid, signal.SIGTERM)
            xvfb.wait()
        os.makedirs(os.path.dirname(os.path.abspath(a.output)), exist_ok=True)
        shot.save(a.output)
        print("screenshot: wrote %s (%dx%d)" % (a.output, shot.size[0], shot.size[1]))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
