#!/usr/bin/python3
"""benchmarks/missions/ is what benchmarks/missions/generate.sh writes (the generator seeds are the
committed truth), the paper's three missions are three of them, and each size has its 10."""
import filecmp
import os
import subprocess
import sys
import tempfile
import unittest

import yaml

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
MISSIONS = os.path.join(ROOT, "benchmarks", "missions")


class MissionSet(unittest.TestCase):
    def test_regenerated_set_is_the_committed_one(self):
        with tempfile.TemporaryDirectory() as out:
            env = dict(os.environ, GLOCAL_GENERATE=os.path.join(sys.argv[1], "glocal_core", "glocal_generate"))
            subprocess.run([os.path.join(MISSIONS, "generate.sh"), out], check=True, env=env)
            written = sorted(os.listdir(out))
            self.assertEqual(len(written), 47)
            for name in written:
                self.assertTrue(filecmp.cmp(os.path.join(out, name), os.path.join(MISSIONS, name), shallow=False), name)

    def test_ten_missions_per_size_the_paper_three_among_them(self):
        sizes = {}
        for name in os.listdir(MISSIONS):
            if not name.endswith(".yaml"):
                continue
            with open(os.path.join(MISSIONS, name)) as f:
                m = yaml.load(f, Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))
            self.assertEqual(len(m["agents"]), 10, name)
            sizes.setdefault(len(m["tasks"]), []).append(name)
        self.assertEqual(sorted(sizes), [50, 100, 150, 300, 1000])
        self.assertTrue(all(len(v) == 10 for v in sizes.values()), {k: len(v) for k, v in sizes.items()})
        for i in (1, 2, 3):
            self.assertEqual(os.path.realpath(os.path.join(MISSIONS, "problem_%d.yaml" % i)),
                             os.path.realpath(os.path.join(ROOT, "config", "missions", "problem_%d.yaml" % i)))

    def test_the_paper_missions_are_the_generators_seeds_1_to_3(self):
        generate = os.path.join(sys.argv[1], "glocal_core", "glocal_generate")
        with tempfile.TemporaryDirectory() as out:
            for i in (1, 2, 3):
                path = os.path.join(out, "p%d.yaml" % i)
                subprocess.run([generate, "--name", "problem_%d" % i, "--tasks", str(50 * i), "--agents", "10",
                                "--capabilities", "4", "--failure-margin", "3", "--seed", str(i), "-o", path],
                               check=True, stdout=subprocess.DEVNULL)
                self.assertTrue(filecmp.cmp(path, os.path.join(ROOT, "config", "missions", "problem_%d.yaml" % i),
                                            shallow=False), i)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])
