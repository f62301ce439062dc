#!/usr/bin/python3
"""Sizes of the ROS node classes (docs/testing.md, "Style"): for every class named *Node, the
lines of code (not blank, not comment) of the .cpp files that define its members, summed over
those files; exits 1 when a class is over --max. The nodes are thin wrappers: what they do that
is not ROS lives in ROS-free classes (docs/design.md).
  scripts/node_sizes.py [--max 300] [SRC_DIR]   (default: src/)"""
import argparse
import collections
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from function_lengths import strip  # noqa: E402

MEMBER = re.compile(r"\b(\w+Node)::~?\w+\s*\(")


def code_lines(text):
    return sum(1 for line in strip(text).splitlines() if line.strip())


def sizes(src):
    per_class = collections.defaultdict(lambda: [0, []])
    for root, _, files in os.walk(src):
        for name in sorted(files):
            if not name.endswith(".cpp"):
                continue
            path = os.path.join(root, name)
            text = open(path, encoding="utf-8").read()
            classes = set(MEMBER.findall(strip(text)))
            if len(classes) > 1:
                raise SystemExit("node_sizes: %s defines members of several nodes (%s)" % (path, ", ".join(sorted(classes))))
            for cls in classes:
                per_class[cls][0] += code_lines(text)
                per_class[cls][1].append(os.path.relpath(path, src))
    return per_class


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--max", type=int, default=300, help="most code lines a node class may have (default 300)")
    ap.add_argument("src", nargs="?", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "src"))
    args = ap.parse_args()
    found = sizes(args.src)
    if not found:
        print("node_sizes: no *Node class found under %s" % args.src, file=sys.stderr)
        return 2
    over = 0
    for cls, (lines, files) in sorted(found.items(), key=lambda kv: -kv[1][0]):
        flag = "  OVER %d" % args.max if lines > args.max else ""
        over += bool(flag)
        print("%-16s %4d lines  %s%s" % (cls, lines, " ".join(files), flag))
    return 1 if over else 0


if __name__ == "__main__":
    sys.exit(main())
