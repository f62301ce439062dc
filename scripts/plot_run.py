#!/usr/bin/python3
"""A mission's timeline: one row per agent, its travel and work on each task, the failures,
who took each repaired task, and the planner's re-plans (docs/running.md, "Watching a mission".

  scripts/plot_run.py RUN -o timeline.png [--title TEXT] [--print]

RUN is a result file (docs/file-formats.md, "Result" or a bag recorded with record:=true (its
world_state and failure topics); both give the same timeline. --print writes the timeline as
text lines instead of (or besides, with -o) the figure.

Exit codes: 0 done; 2 bad input (unreadable file, not a result or a bag, a result written
before the timeline keys existed).
"""
import argparse
import os
import sys

import yaml

# Matplotlib's tab10 with its grey replaced by indigo (a grey row would read like a failed agent's
# greyed-out one), as the viz node's agent colours (src/glocal_viz/src/mission_view.cpp).
AGENT_COLORS = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#393b79",
                "#bcbd22", "#17becf"]


class BadInput(Exception):
    pass


class Timeline:
    """What the figure shows, from either source (ticks: tick k covers [k, k + 1))."""

    def __init__(self):
        self.mission = ""
        self.approach = ""
        self.agents = []        # agent names, mission order when known
        self.segments = []      # (agent, kind "travel" | "work", start, end, task)
        self.failures = []      # (agent, tick, cause, kind)
        self.repaired = {}      # task -> failed agent it was taken from
        self.replans = []       # (requested_tick, effective_tick)
        self.makespan = 0

    def lines(self):
        out = ["mission %s approach %s makespan %d" % (self.mission, self.approach, self.makespan)]
        for s in sorted(self.segments, key=lambda s: (s[0], s[2], s[1] != "travel")):
            out.append("%s %s %d %d %s" % s)
        for f in sorted(self.failures, key=lambda f: (f[1], f[0])):
            out.append("failure %s %d %s %s" % f)
        completer = {s[4]: s[0] for s in self.segments if s[1] == "work"}
        for task, victim in sorted(self.repaired.items()):
            out.append("repaired %s %s -> %s" % (task, victim, completer.get(task, "none")))
        for r in self.replans:
            out.append("replan %d %d" % r)
        return out


def add_completion(t, task, agent, travel, work, done):
    t.segments.append((agent, "travel", travel, work, task))
    t.segments.append((agent, "work", work, done + 1, task))
    t.makespan = max(t.makespan, done + 1)


def from_result(path, doc):
    t = Timeline()
    t.mission, t.approach = str(doc.get("mission", "")), str(doc.get("approach", ""))
    completions = doc.get("completions") or {}
    agents = set()
    for task, c in completions.items():
        for key in ("agent", "tick", "travel_start_tick", "work_start_tick"):
            if key not in c:
                raise BadInput("%s: completions.%s has no '%s' (a result written before the timeline keys; "
                               "run the mission again)" % (path, task, key))
        agents.add(c["agent"])
        # A task done within a tick has no travel: a zero-length segment, skipped when drawn.
        add_completion(t, task, c["agent"], int(c["travel_start_tick"]), int(c["work_start_tick"]), int(c["tick"]))
    for f in sorted(doc.get("failures") or [], key=lambda f: int(f["tick"])):
        agents.add(f["agent"])
        t.failures.append((f["agent"], int(f["tick"]), f.get("cause", "injected"), f.get("kind", "full")))
        # A task handed on more than once was last taken from the latest failure that listed it.
        for task in f.get("tasks") or []:
            if task in completions and completions[task]["agent"] != f["agent"]:
                t.repaired[task] = f["agent"]
    t.replans = [(int(r["requested_tick"]), int(r["effective_tick"])) for r in doc.get("replan_intervals") or []]
    t.agents = sorted(agents, key=agent_order)
    return t


def agent_order(name):
    digits = "".join(ch for ch in name if ch.isdigit())
    return (int(digits) if digits else 0, name)


def from_bag(path):
    """The same timeline from the recorded topics, by the environment's own rules
    (src/glocal_environment/src/world_book.cpp, referee.cpp)."""
    try:
        import rosbag  # Debian's python3-rosbag: run under /usr/bin/python3
    except ImportError as e:
        raise BadInput("%s: reading a bag needs Debian's rosbag module (run under /usr/bin/python3): %s" % (path, e))
    t = Timeline()
    stretch = {}      # agent -> [task, since, working_since]
    done = {}         # task -> (agent, tick, travel, work)
    allocated_at = {}  # (agent, tick) -> allocated tasks in that tick's world state
    failures = []
    pending_since = None
    last_tick = None
    try:
        bag = rosbag.Bag(path)
    except Exception as e:  # rosbag raises its own ROSBagException, or OSError
        raise BadInput("%s: not a readable bag: %s" % (path, e))
    with bag:
        # record:=true stores the topics by their relative names ("world_state"); accept both.
        wanted = ["world_state", "failure", "plan"]
        for topic, msg, _ in bag.read_messages(topics=wanted + ["/" + t for t in wanted]):
            topic = "/" + topic.lstrip("/")
            if topic == "/plan":
                t.mission = t.mission or msg.mission
                continue
            if topic == "/failure":
                failures.append((msg.agent, int(msg.tick), msg.cause, msg.kind or "full"))
                continue
            if last_tick is not None and msg.tick <= last_tick:
                continue  # a world state sent again (message loss resends)
            last_tick = msg.tick
            for a in msg.agents:
                if a.agent not in t.agents:
                    t.agents.append(a.agent)
                allocated_at[(a.agent, msg.tick)] = list(a.allocated_tasks)
                s = stretch.get(a.agent, [None, 0, None])
                for task in a.completed_now:
                    if task not in done:
                        if s[0] == task:
                            done[task] = (a.agent, msg.tick, s[1], s[2] if s[2] is not None else msg.tick)
                        else:
                            done[task] = (a.agent, msg.tick, msg.tick, msg.tick)
                current = a.current_task or None
                if current != s[0]:
                    s = [current, msg.tick, None]
                if current and s[2] is None and a.work_done_s > 0:
                    s[2] = msg.tick
                stretch[a.agent] = s
            if msg.replan_pending and pending_since is None:
                pending_since = int(msg.replan_requested_tick)
            elif not msg.replan_pending and pending_since is not None:
                t.replans.append((pending_since, int(msg.tick)))
                pending_since = None
    if last_tick is None:
        raise BadInput("%s: no world_state messages (record with record:=true)" % path)
    for task, (agent, tick, travel, work) in done.items():
        add_completion(t, task, agent, travel, work, tick)
    for agent, tick, cause, kind in sorted(failures, key=lambda f: f[1]):
        t.failures.append((agent, tick, cause, kind))
        # The tasks it left: its allocation in the world state of the failure's tick; a repaired
        # one is any of them that another agent completed.
        for task in allocated_at.get((agent, tick), []):
            if task in done and done[task][0] != agent:
                t.repaired[task] = agent
    t.agents.sort(key=agent_order)
    return t


def load(path):
    if not os.path.isfile(path):
        raise BadInput("%s: no such file" % path)
    with open(path, "rb") as f:
        head = f.read(13)
    if head.startswith(b"#ROSBAG V2.0"):
        return from_bag(path)
    try:
        with open(path) as f:
            doc = yaml.safe_load(f)
    except (yaml.YAMLError, UnicodeDecodeError) as e:
        raise BadInput("%s: neither a bag nor a result YAML: %s" % (path, e))
    if not isinstance(doc, dict) or "completions" not in doc or "makespan_ticks" not in doc:
        raise BadInput("%s: not a result file (no 'completions' / 'makespan_ticks')" % path)
    return from_result(path, doc)


def plot(t, out, title):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Patch
    from matplotlib.lines import Line2D

    rows = {a: i for i, a in enumerate(t.agents)}
    color = {a: AGENT_COLORS[i % len(AGENT_COLORS)] for i, a in enumerate(t.agents)}
    fig, ax = plt.subplots(figsize=(11, 0.45 * len(t.agents) + 1.8))
    for start, end in t.replans:
        ax.axvspan(start + 1, end, color="0.6", alpha=0.25, lw=0, zorder=0)
    for agent, kind, start, end, task in t.segments:
        if end <= start:
            continue
        y = rows[agent]
        victim = t.repaired.get(task)
        if kind == "travel":
            ax.barh(y, end - start, left=start, height=0.28, color=color[agent], alpha=0.35, lw=0, zorder=2)
        else:
            ax.barh(y, end - start, left=start, height=0.62, color=color[agent], lw=0.4, zorder=3,
                    edgecolor=color[victim] if victim else "white", hatch="////" if victim else None)
    for agent, tick, cause, kind in t.failures:
        y = rows[agent]
        ax.plot([tick], [y], marker="X", ms=12, color="red", mec="black", mew=0.8, zorder=5)
        ax.annotate("%s%s" % (cause, "" if kind == "full" else ", partial"), (tick, y), xytext=(6, 7),
                    textcoords="offset points", fontsize=8, color="red")
        if kind == "full":  # nothing more to do for it: grey out the rest of its row
            ax.barh(y, max(t.makespan - tick, 0), left=tick, height=0.62, color="0.85", lw=0, zorder=1)
    ax.set_yticks(range(len(t.agents)))
    ax.set_yticklabels(t.agents)
    ax.invert_yaxis()
    ax.set_xlim(0, max(t.makespan, 1) * 1.01)
    ax.set_xlabel("tick")
    ax.grid(axis="x", alpha=0.3)
    ax.set_title(title or "%s, %s: makespan %d ticks, %d failure(s), %d planner re-plan(s)" % (
        t.mission or "mission", t.approach or "?", t.makespan, len(t.failures), len(t.replans)), fontsize=10)
    handles = [Patch(color="0.4", alpha=0.35, label="travel"), Patch(color="0.4", label="work"),
               Patch(facecolor="0.4", edgecolor="white", hatch="////", label="repaired task (hatch: failed agent's colour)"),
               Line2D([], [], marker="X", ls="", color="red", mec="black", label="failure"),
               Patch(color="0.6", alpha=0.25, label="planner re-plan")]
    ax.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, -0.09 - 0.4 / (len(t.agents) + 2)), ncol=5,
              fontsize=8, frameon=False)
    fig.tight_layout()
    fig.savefig(out, dpi=150)
    plt.close(fig)


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                epilog=__doc__.split("\n\n", 1)[1], formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("run", metavar="RUN", help="a result YAML or a bag recorded with record:=true")
    p.add_argument("-o", "--output", help="figure file (PNG, PDF or SVG by its extension)")
    p.add_argument("--title", default="", help="figure title (default: mission, approach, makespan, failures)")
    p.add_argument("--print", action="store_true", help="print the timeline as text lines")
    a = p.parse_args(argv)
    if not a.output and not a.print:
        p.error("nothing to do: give -o FILE and/or --print")
    try:
        t = load(a.run)
    except BadInput as e:
        print("plot_run: %s" % e, file=sys.stderr)
        return 2
    if a.print:
        print("\n".join(t.lines()))
    if a.output:
        plot(t, a.output, a.title)
        print("plot_run: wrote %s (%d agents, makespan %d ticks)" % (a.output, len(t.agents), t.makespan),
              file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
