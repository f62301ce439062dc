#!/usr/bin/python3
"""Turn a machines file into the roslaunch file that starts the agents across machines.

    machines_launch.py MACHINES.yaml --agents N --out FILE.launch

benchmark.launch runs this (launch arg machines:=MACHINES.yaml) and includes FILE.launch in place
of launch/agents.launch: one <machine> element per remote machine and one agent node per robot,
on the machine the file names, or on the machine roslaunch runs on when it names none.
docs/scale.md, "Several machines" gives the format and the ROS_IP / ROS_MASTER_URI / ssh set-up:

    machines:
      - name: field                 # [A-Za-z][A-Za-z0-9_]*, not "local"
        address: 10.77.0.2          # host name or IP address roslaunch reaches by ssh
        user: root                  # optional: ssh user (default: roslaunch's ~/.ssh/config)
        ssh_port: 22                # optional
        env_loader: /path/env.sh    # optional: default remote_env.sh of glocal_bringup's scripts/
        timeout_s: 30               # optional: how long roslaunch waits for the machine [s]
        agents: [agent_5, agent_6]  # the agents this machine runs

A bad file ends the launch before any node starts: the message names the file, the field and
the value, and the exit code is 2.
"""
import argparse
import os
import re
import sys
from xml.sax.saxutils import quoteattr

import yaml

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import launch_stop  # noqa: E402

# The env-loader next to this file: src/glocal_bringup/scripts/ in the source tree,
# share/glocal_bringup/scripts/ installed.
DEFAULT_ENV_LOADER = os.path.join(os.path.dirname(os.path.realpath(__file__)), "remote_env.sh")
NAME = re.compile(r"^[A-Za-z][A-Za-z0-9_]*$")
KNOWN = {"name", "address", "user", "ssh_port", "env_loader", "timeout_s", "agents"}


class BadMachines(Exception):
    pass


def parse(path, agent_count):
    """[(machine dict, [agent names])], {agent name: machine name} from the file at `path`."""
    try:
        with open(path) as f:
            doc = yaml.safe_load(f)
    except OSError as e:
        raise BadMachines("%s: cannot read: %s" % (path, e.strerror))
    except yaml.YAMLError as e:
        raise BadMachines("%s: not YAML: %s" % (path, str(e).replace("\n", " ")))
    if not isinstance(doc, dict) or not isinstance(doc.get("machines"), list) or not doc["machines"]:
        raise BadMachines("%s: machines: expected a non-empty list of machines" % path)
    unknown_top = sorted(set(doc) - {"machines"})
    if unknown_top:
        raise BadMachines("%s: unknown key '%s' (expected: machines)" % (path, unknown_top[0]))
    agents = ["agent_%d" % i for i in range(agent_count)]
    placed = {}
    machines = []
    for i, m in enumerate(doc["machines"]):
        where = "%s: machines[%d]" % (path, i)
        if not isinstance(m, dict):
            raise BadMachines("%s: expected a mapping, got %r" % (where, m))
        unknown = sorted(set(m) - KNOWN)
        if unknown:
            raise BadMachines("%s.%s: unknown key (expected one of %s)" % (where, unknown[0], ", ".join(sorted(KNOWN))))
        name = m.get("name")
        if not isinstance(name, str) or not NAME.match(name) or name == "local":
            raise BadMachines("%s.name: %r is not a machine name ([A-Za-z][A-Za-z0-9_]*, not 'local')" % (where, name))
        if any(name == other["name"] for other in machines):
            raise BadMachines("%s.name: '%s' is named twice" % (where, name))
        address = m.get("address")
        if not isinstance(address, str) or not address.strip() or any(c.isspace() for c in address):
            raise BadMachines("%s.address: %r is not a host name or IP address" % (where, address))
        port = m.get("ssh_port", 22)
        if not isinstance(port, int) or isinstance(port, bool) or not 0 < port < 65536:
            raise BadMachines("%s.ssh_port: %r is not a port (1-65535)" % (where, port))
        timeout = m.get("timeout_s", 30)
        if not isinstance(timeout, (int, float)) or isinstance(timeout, bool) or timeout <= 0:
            raise BadMachines("%s.timeout_s: %r is not a positive number of seconds" % (where, timeout))
        user = m.get("user")
        if user is not None and (not isinstance(user, str) or not user):
            raise BadMachines("%s.user: %r is not a user name" % (where, user))
        loader = m.get("env_loader", DEFAULT_ENV_LOADER)
        if not isinstance(loader, str) or not os.path.isabs(loader):
            raise BadMachines("%s.env_loader: %r is not an absolute path (it is run on that machine)" % (where, loader))
        names = m.get("agents", [])
        if not isinstance(names, list) or not all(isinstance(a, str) for a in names):
            raise BadMachines("%s.agents: expected a list of agent names, got %r" % (where, names))
        for a in names:
            if a not in agents:
                raise BadMachines("%s.agents: '%s' is not an agent of this run (agent_0 .. agent_%d)" % (where, a, agent_count - 1))
            if a in placed:
                raise BadMachines("%s.agents: '%s' already runs on machine '%s'" % (where, a, placed[a]))
            placed[a] = name
        machines.append({"name": name, "address": address, "user": user, "ssh_port": port,
                         "timeout_s": float(timeout), "env_loader": loader})
    return machines, placed


def launch_xml(machines, placed, agent_count, output):
    agent_launch = "$(find glocal_bringup)/launch/agent.launch"  # resolved by roslaunch, in any workspace
    lines = ['<?xml version="1.0"?>',
             "<!-- Written by scripts/machines_launch.py for one run; every run writes it anew. -->",
             "<launch>"]
    for m in machines:
        attrs = [("name", m["name"]), ("address", m["address"]), ("ssh-port", str(m["ssh_port"])),
                 ("env-loader", m["env_loader"]), ("timeout", "%g" % m["timeout_s"]), ("default", "never")]
        if m["user"]:
            attrs.append(("user", m["user"]))
        lines.append("  <machine %s/>" % " ".join("%s=%s" % (k, quoteattr(v)) for k, v in attrs))
    for i in range(agent_count):
        agent = "agent_%d" % i
        lines.append("  <include file=%s>" % quoteattr(agent_launch))
        lines.append("    <arg name=\"agent\" value=\"%s\"/>" % agent)
        lines.append("    <arg name=\"output\" value=%s/>" % quoteattr(output))
        lines.append("    <arg name=\"machine\" value=\"%s\"/>" % placed.get(agent, ""))
        lines.append("  </include>")
    lines.append("</launch>")
    return "\n".join(lines) + "\n"


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                epilog=__doc__.split("\n\n", 2)[2], formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("machines", help="machines YAML file")
    p.add_argument("--agents", type=int, required=True, help="number of agents of the run (agent_0 .. agent_N-1)")
    p.add_argument("--out", required=True, help="launch file to write")
    p.add_argument("--output", default="log", help="output of the agent nodes: log | screen")
    args = p.parse_args(argv)
    if args.agents < 1:
        print("machines_launch: --agents: %d is not a number of agents (>= 1)" % args.agents, file=sys.stderr)
        launch_stop.stop_roslaunch("machines_launch")
        return 2
    try:
        machines, placed = parse(args.machines, args.agents)
    except BadMachines as e:
        print("machines_launch: %s" % e, file=sys.stderr)
        launch_stop.stop_roslaunch("machines_launch")
        return 2
    tmp = args.out + ".tmp"
    with open(tmp, "w") as f:
        f.write(launch_xml(machines, placed, args.agents, args.output))
    os.replace(tmp, args.out)
    remote = ", ".join("%s: %d agents" % (m["name"], sum(1 for a in placed.values() if a == m["name"])) for m in machines)
    # roslaunch stores what a <param command> prints: keep it one line.
    print("%d agents, %d here, %s" % (args.agents, args.agents - len(placed), remote))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
