#!/usr/bin/python3
"""Fuzzing the bad-input paths (docs/testing.md, "Fuzzing": glocal_fuzz for a bounded time per reader
on the committed seed corpus (test/fuzz/corpus/), then the command-line tool on some of the
inputs it rejected: no crash, no hang, every rejection a message naming the file and exit 2.

usage: test_fuzz.py DEVEL_LIB_DIR CORPUS_DIR MISSION.yaml [SECONDS_PER_READER]
"""
import os
import subprocess
import sys
import tempfile
import unittest

LIB, CORPUS, MISSION = sys.argv[1:4]
SECONDS = sys.argv[4] if len(sys.argv) > 4 else "15"
FUZZ = os.path.join(LIB, "glocal_planner", "glocal_fuzz")
PLAN = os.path.join(LIB, "glocal_planner", "glocal_plan")
KEEP = 12


class Fuzz(unittest.TestCase):
    def fuzz(self, target, work):
        r = subprocess.run([FUZZ, target, os.path.join(CORPUS, target), "--seconds", SECONDS, "--seed", "1",
                            "--work", work, "--keep-rejected", str(KEEP)], capture_output=True, text=True, errors="replace", timeout=300)
        print(r.stdout.strip())
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        rejected = sorted(os.path.join(work, f) for f in os.listdir(work) if f.startswith("rejected-"))
        self.assertEqual(len(rejected), KEEP, "the fuzzer kept fewer rejected inputs than asked")
        return rejected

    def cli_rejects(self, cmd, named):
        r = subprocess.run(cmd, capture_output=True, text=True, errors="replace", timeout=60, stdin=subprocess.DEVNULL)
        self.assertEqual(r.returncode, 2, "%s: exit %d\n%s" % (" ".join(cmd), r.returncode, r.stderr))
        self.assertIn(named, r.stderr, "the message does not name the file")

    def test_mission_loader(self):
        with tempfile.TemporaryDirectory() as work:
            for i, path in enumerate(self.fuzz("mission", work)):
                sample = os.path.join(work, "sample_%d.yaml" % i)
                os.rename(path, sample)
                self.cli_rejects([PLAN, sample, "--generations", "1"], sample)

    def test_tsplib_reader(self):
        with tempfile.TemporaryDirectory() as work:
            for i, path in enumerate(self.fuzz("tsplib", work)):
                sample = os.path.join(work, "sample_%d.tsp" % i)
                os.rename(path, sample)
                self.cli_rejects([PLAN, sample, "--agents", "3", "--generations", "1"], sample)

    def test_planner_parameter_reader(self):
        with tempfile.TemporaryDirectory() as work:
            for i, path in enumerate(self.fuzz("planner", work)):
                sample = os.path.join(work, "planner_%d.yaml" % i)
                os.rename(path, sample)
                self.cli_rejects([PLAN, MISSION, "--config", sample], sample)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
