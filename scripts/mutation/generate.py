"""The generated sweep: operator mutants over every non-test source line of the C++ packages
(docs/testing.md, "Generated mutants"). Nobody chose these bugs, so they find the holes nobody
thought of.

Operators, each one edit of one line:
  rel     a relational or equality operator flipped: < <=, <= <, > >=, >= >, == !=, != ==
  const   an integer literal plus or minus one
  negate  the condition of an if or while negated
  delete  a statement that publishes, assigns or returns removed

Lines are read with string and character literals and comments masked, so no operator is
looked for inside them; preprocessor lines are skipped.
"""
import fnmatch
import glob
import hashlib
import os
import random
import re

from .manifest import occurrences

REL_FLIPS = {"<": "<=", "<=": "<", ">": ">=", ">=": ">", "==": "!=", "!=": "=="}
REL = re.compile(r"(?<=\s)(<=|>=|==|!=|<|>)(?=\s)")
INT = re.compile(r"(?<![\w.'])(?<![pPeE][+-])(\d+)(?![\w.'])")
COND = re.compile(r"\b(if|while)\s*\(")
ASSIGN = re.compile(r"^\s*[\w.\[\]*:>-]+(\(\))?\s*(=|\+=|-=|\*=|/=|\|=|&=|\^=)\s")
RETURN = re.compile(r"^\s*return\b")
PUBLISH = re.compile(r"\bpublish\w*\s*\(")
OPERATORS = ("rel", "const", "negate", "delete")


def source_files(root, pattern=None):
    """The non-test C++ files of src/: every package's src/ and include/, but the fuzzer."""
    files = sorted(glob.glob(os.path.join(root, "src", "*", "src", "*.cpp")) +
                   glob.glob(os.path.join(root, "src", "*", "include", "**", "*.h"), recursive=True))
    # glocal_fuzz is a test harness (the fuzzer of glocal_fuzz_readers), not code under test.
    rels = [os.path.relpath(f, root) for f in files if not f.endswith("_fuzz_main.cpp")]
    if pattern:
        rels = [r for r in rels if any(fnmatch.fnmatch(r, p) for p in pattern.split(","))]
    return rels


def mask(lines):
    """Each line with string/char literals, comments and preprocessor lines blanked (same length),
    so the operators only see code."""
    out, in_block = [], False
    for line in lines:
        chars, i, quote = list(line.rstrip("\n")), 0, None
        if not in_block and line.lstrip().startswith("#"):
            out.append(" " * len(chars))
            continue
        while i < len(chars):
            c, nxt = chars[i], chars[i + 1] if i + 1 < len(chars) else ""
            if in_block:
                if c == "*" and nxt == "/":
                    chars[i] = chars[i + 1] = " "
                    in_block = False
                    i += 2
                    continue
                chars[i] = " "
            elif quote:
                if c == "\\":
                    chars[i] = " "
                    if i + 1 < len(chars):
                        chars[i + 1] = " "
                    i += 2
                    continue
                if c == quote:
                    quote = None
                else:
                    chars[i] = " "
            elif c == "/" and nxt == "/":
                for k in range(i, len(chars)):
                    chars[k] = " "
                break
            elif c == "/" and nxt == "*":
                chars[i] = chars[i + 1] = " "
                in_block = True
                i += 2
                continue
            elif c in "\"'":
                quote = c
            i += 1
        out.append("".join(chars))
    return out


def balanced_close(text, open_at):
    depth = 0
    for i in range(open_at, len(text)):
        if text[i] == "(":
            depth += 1
        elif text[i] == ")":
            depth -= 1
            if depth == 0:
                return i
    return -1


def line_mutants(code, line):
    """[(operator, mutated line)] for one source line; `code` is the line masked."""
    out = []
    for m in REL.finditer(code):
        op = m.group(1)
        out.append(("rel", line[:m.start()] + REL_FLIPS[op] + line[m.end():]))
    for m in INT.finditer(code):
        value = int(m.group(1))
        for v in (value + 1, value - 1):
            out.append(("const", line[:m.start()] + str(v) + line[m.end():]))
    for m in COND.finditer(code):
        if re.match(r"\s*constexpr", code[m.end() - 1:].lstrip("(")):
            continue
        close = balanced_close(code, m.end() - 1)
        if close > 0:
            inner = line[m.end():close]
            out.append(("negate", line[:m.end()] + "!(" + inner + ")" + line[close:]))
    stripped = code.strip()
    if stripped.endswith(";") and code.count("(") == code.count(")") and not stripped.startswith(("for", "case")):
        if PUBLISH.search(code) or ASSIGN.match(code) or RETURN.match(code):
            out.append(("delete", "\n" if line.endswith("\n") else ""))
    return out


def candidates(root, pattern=None):
    """Every generated mutant of the tree: dicts id, file, line, op, original, mutated. The id
    names the file, the line's text (by hash, so it survives edits elsewhere; with its rank when the
    same text stands on several lines), the operator and its place in the line."""
    result = []
    for rel in source_files(root, pattern):
        with open(os.path.join(root, rel)) as f:
            lines = f.readlines()
        seen = {}
        for n, (code, line) in enumerate(zip(mask(lines), lines), 1):
            if not code.strip():
                continue
            digest = hashlib.sha1(line.strip().encode()).hexdigest()[:8]
            # The same text on several lines of a file: the second and later ones are told apart by
            # their rank among them.
            seen[digest] = seen.get(digest, 0) + 1
            if seen[digest] > 1:
                digest += "#%d" % seen[digest]
            lo, hi = unique_window(lines, n - 1)
            for k, (op, mutated) in enumerate(line_mutants(code, line)):
                if mutated == line:
                    continue
                result.append({"id": "%s:%s:%s:%d" % (rel, digest, op, k), "file": rel, "line": n, "op": op,
                               "original": line.rstrip("\n"), "mutated": mutated.rstrip("\n"),
                               "before": lines[lo:n - 1], "after": lines[n:hi]})
    return result


def unique_window(lines, i):
    """The smallest window of lines around line i whose text occurs once in the file, so that a
    line repeated elsewhere (a `return false;`) is still one place."""
    content = "".join(lines)
    for size in range(0, len(lines)):
        for up in range(0, size + 1):
            lo, hi = i - up, i + 1 + size - up
            if lo < 0 or hi > len(lines):
                continue
            if occurrences(content, "".join(lines[lo:hi])) == 1:
                return lo, hi
    return 0, len(lines)



def ordered(cands, seed):
    cands = list(cands)
    random.Random(seed).shuffle(cands)
    return cands


def as_manifest_mutant(c, tests):
    """A generated mutant in the shape of a manifest mutant (one edit: its line)."""
    return {"name": c["id"], "path": c["file"], "rule": "generated %s at %s:%d" % (c["op"], c["file"], c["line"]),
            "tests": tests, "test_files": [],
            "edits": [{"file": c["file"], "anchor": "".join(c["before"]) + c["original"] + "\n" + "".join(c["after"]),
                       "replacement": "".join(c["before"]) + c["mutated"] + "\n" + "".join(c["after"])}]}


# The ctest entries run against a generated mutant, by where its file is: every gtest suite (they
# cover the core libraries, a second or less each), the entries the hand-written mutants of the same
# file name, and for the code only whole runs reach (nodes, command-line mains) these:
NODE_TESTS = ["mission_failures__approach_glocal__failures_2", "mission_failures__approach_planner__failures_1",
              "rostest_local_repair", "research__approach_glocal__failure_kind_partial",
              "precedence__approach_glocal__failures_2"]
SYSTEM_TESTS = [
    ("src/glocal_viz/src/viz_*", ["rostest_viz"]),
    ("src/*/src/*_main.cpp", ["glocal_tools_cli", "glocal_planner_cli"]),
    ("src/glocal_agent/src/agent_node*", NODE_TESTS),
    ("src/glocal_environment/src/environment_node*", NODE_TESTS),
    ("src/glocal_environment/src/relay_node*", NODE_TESTS),
    ("src/glocal_clock/src/clock_node*", NODE_TESTS + ["clock_barrier"]),
    ("src/glocal_planner/src/planner_node*", NODE_TESTS + ["rostest_planner_requests"]),
    ("src/glocal_ros/src/*", NODE_TESTS),
]


def covering_tests(rel, hand_mutants):
    tests = ["_gtest_"]
    for m in hand_mutants:
        if any(e["file"] == rel for e in m["edits"]):
            tests += m["tests"]
    for pattern, extra in SYSTEM_TESTS:
        if fnmatch.fnmatch(rel, pattern):
            tests += extra
    return list(dict.fromkeys(tests))
