#!/usr/bin/python3
"""Function lengths of the C++ sources (docs/testing.md, "Style"): lists every function (or lambda
defined at namespace scope) longer than --max lines, longest first, and exits 1 if there is one.
  scripts/function_lengths.py [--max 60] [--top 3] [PATH...]   (default: src/)
A function's length counts its lines from the one holding its name to its closing brace."""
import argparse
import os
import re
import sys


def strip(text):
    """Comments and string/char literals blanked, newlines kept (line numbers stay right)."""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append("\n" * text.count("\n", i, j))
            i = j
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            out.append(c + c)
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def functions(path):
    """(name, first line, last line) of each function body in the file."""
    text = strip(open(path, encoding="utf-8").read())
    found, stack, head_start = [], [], 0
    line = 1
    for i, c in enumerate(text):
        if c == "\n":
            line += 1
        elif c in ";{}":
            if c == "{":
                head = text[head_start:i]
                outer = all(kind != "function" for kind, _, _ in stack)
                words = head.split()
                if re.match(r"\s*(namespace|extern)\b", head) or (words[:1] in (["class"], ["struct"], ["union"], ["enum"])
                                                                    or re.search(r"\b(class|struct|union)\s+\w+[^()]*$", head)):
                    kind = "scope"
                elif outer and "(" in head and not re.search(r"=\s*$", head.strip()):
                    kind = "function"
                else:
                    kind = "block"
                name, first = "", line
                if kind == "function":
                    m = re.search(r"([\w:~<>]+)\s*\(", head)
                    name = m.group(1) if m else "?"
                    # the line holding the name: newlines after it in the head are not yet counted
                    first = line - head[m.start():].count("\n") if m else line
                stack.append((kind, name, first))
            elif c == "}" and stack:
                kind, name, first = stack.pop()
                if kind == "function":
                    found.append((name, first, line))
            head_start = i + 1
    return found


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--max", type=int, default=60, help="longest allowed, in lines (default 60)")
    ap.add_argument("--top", type=int, default=3, help="also print the longest N (default 3)")
    ap.add_argument("paths", nargs="*", default=[os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "src")])
    args = ap.parse_args()
    rows = []
    for root in args.paths:
        for d, _, files in os.walk(root):
            for f in sorted(files):
                if f.endswith((".cpp", ".h")):
                    p = os.path.join(d, f)
                    rows += [(last - first + 1, os.path.relpath(p), name, first) for name, first, last in functions(p)]
    rows.sort(reverse=True)
    for n, p, name, first in rows[: args.top]:
        print("%4d lines  %s:%d  %s" % (n, p, first, name))
    over = [r for r in rows if r[0] > args.max]
    if over:
        print("function_lengths: %d function(s) over %d lines:" % (len(over), args.max))
        for n, p, name, first in over:
            print("  %4d  %s:%d  %s" % (n, p, first, name))
        return 1
    print("function_lengths: no function over %d lines (%d functions)" % (args.max, len(rows)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
