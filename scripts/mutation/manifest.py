"""The hand-written mutants: one YAML file per mutant in test/mutants/ (docs/testing.md).

    rule: 'eq. 4: an agent without the task''s capability is unwilling (w = -1)'
    tests: [_ctest_glocal_agent_gtest_glocal_agent_test]   # ctest entries (names or regexes)
    test_files: [test/scripts/helper.py]                    # optional: more files of its tests
    edits:
    - file: src/glocal_agent/src/willingness.cpp
      anchor: |                 # whole lines that must occur exactly once in the file
        ...
      replacement: |            # what they become in the mutant
        ...

An anchor is matched as text, line-aligned, so it survives any edit elsewhere in the file; when
it occurs zero or several times the mutant is stale and the check refuses it, naming it.
The file name (NN_name.yaml) is the mutant's name; other files of the folder are not mutants.
"""
import os
import re

import yaml

KEYS = {"rule", "tests", "edits", "test_files"}
EDIT_KEYS = {"file", "anchor", "replacement"}


class ManifestError(Exception):
    """A mutant file that cannot be read, or a mutant that no longer fits the code."""


def load(directory):
    """Every mutant of `directory` (sorted by file name) as a dict: name, path, rule, tests,
    test_files, edits. Raises ManifestError naming the file and the field."""
    mutants = []
    for f in sorted(os.listdir(directory)):
        if re.match(r"\d+_\w+\.yaml$", f):  # NN_name.yaml (full_check.yaml is the check's record)
            mutants.append(read(os.path.join(directory, f)))
    return mutants


def read(path):
    name = os.path.basename(path)[:-len(".yaml")]
    try:
        with open(path) as f:
            doc = yaml.safe_load(f)
    except (OSError, yaml.YAMLError) as e:
        raise ManifestError("%s: cannot be read: %s" % (path, e))
    if not isinstance(doc, dict):
        raise ManifestError("%s: must be a mapping with rule, tests and edits" % path)
    unknown = set(doc) - KEYS
    if unknown:
        raise ManifestError("%s: unknown key '%s' (expected %s)" % (path, sorted(unknown)[0], ", ".join(sorted(KEYS))))
    rule, tests, edits = doc.get("rule"), doc.get("tests"), doc.get("edits")
    if not isinstance(rule, str) or not rule.strip():
        raise ManifestError("%s: 'rule' must be a non-empty string (the rule the mutant breaks)" % path)
    if not isinstance(tests, list) or not tests or not all(isinstance(t, str) and t for t in tests):
        raise ManifestError("%s: 'tests' must be a non-empty list of ctest names or regexes, got %r" % (path, tests))
    test_files = doc.get("test_files", [])
    if not isinstance(test_files, list) or not all(isinstance(t, str) for t in test_files):
        raise ManifestError("%s: 'test_files' must be a list of paths, got %r" % (path, test_files))
    if not isinstance(edits, list) or not edits:
        raise ManifestError("%s: 'edits' must be a non-empty list of {file, anchor, replacement}" % path)
    for k, e in enumerate(edits, 1):
        if not isinstance(e, dict) or set(e) != EDIT_KEYS:
            raise ManifestError("%s: edit %d must have exactly the keys file, anchor, replacement" % (path, k))
        if not all(isinstance(e[key], str) for key in EDIT_KEYS) or not e["anchor"].strip():
            raise ManifestError("%s: edit %d: file, anchor and replacement must be strings, the anchor not blank" % (path, k))
        if e["anchor"] == e["replacement"]:
            raise ManifestError("%s: edit %d: the replacement equals the anchor (no mutation)" % (path, k))
    return {"name": name, "path": path, "rule": rule.strip(), "tests": tests, "test_files": test_files,
            "edits": edits}


def occurrences(content, anchor):
    """How often `anchor` occurs in `content` starting at the beginning of a line."""
    hay, needle = "\n" + content, "\n" + anchor
    count, at = 0, hay.find(needle)
    while at != -1:
        count += 1
        at = hay.find(needle, at + 1)
    return count


def replace_once(content, anchor, replacement):
    hay = "\n" + content
    at = hay.find("\n" + anchor) + 1
    return (hay[:at] + replacement + hay[at + len(anchor):])[1:]


def mutated_contents(root, mutant):
    """{file: (original, mutated)} for the mutant's edits, applied in order; raises ManifestError
    naming the mutant when a file is missing or an anchor does not occur exactly once."""
    contents = {}
    for k, e in enumerate(mutant["edits"], 1):
        path = os.path.join(root, e["file"])
        if e["file"] not in contents:
            try:
                with open(path) as f:
                    text = f.read()
            except OSError as err:
                raise ManifestError("mutant %s: edit %d: %s: %s" % (mutant["name"], k, e["file"], err.strerror))
            contents[e["file"]] = (text, text)
        original, current = contents[e["file"]]
        n = occurrences(current, e["anchor"])
        if n != 1:
            first = e["anchor"].strip().splitlines()[0].strip()
            raise ManifestError("mutant %s (%s): edit %d: the anchor in %s occurs %d times, must be exactly once "
                                "(stale: bring the mutant up to date with the code): '%s'" % (
                                    mutant["name"], mutant["path"], k, e["file"], n, first[:80]))
        contents[e["file"]] = (original, replace_once(current, e["anchor"], e["replacement"]))
    return contents


def stale(root, mutants):
    """One message per mutant whose edits do not apply to the tree at `root`."""
    problems = []
    for m in mutants:
        try:
            mutated_contents(root, m)
        except ManifestError as e:
            problems.append(str(e))
    return problems


class Applied:
    """The mutant written into the tree at `root` for the `with` block, the originals restored after
    (also on an exception or Ctrl-C)."""

    def __init__(self, root, mutant):
        self.root, self.contents = root, mutated_contents(root, mutant)

    def __enter__(self):
        for rel, (_, mutated) in self.contents.items():
            write(os.path.join(self.root, rel), mutated)
        return self

    def __exit__(self, *exc):
        for rel, (original, _) in self.contents.items():
            write(os.path.join(self.root, rel), original)
        return False


def write(path, text):
    mode = os.stat(path).st_mode
    with open(path, "w") as f:
        f.write(text)
    os.chmod(path, mode)
