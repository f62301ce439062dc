#!/usr/bin/python3
"""The mutation check's own machinery, without building anything: every mutant of the manifest
applies to the tree; a stale anchor (missing, or found twice) fails the check naming the mutant;
a mutant's file is restored after a failure; the bounded selection follows changed files and draws
its sample from the commit; the generated sweep's operators on a hand-written C++ snippet."""
import os
import re
import shutil
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.realpath(os.path.join(HERE, "..", ".."))
CHECK = os.path.join(ROOT, "scripts", "mutation_check.py")
sys.path.insert(0, os.path.join(ROOT, "scripts"))
from mutation import generate, manifest, selection  # noqa: E402

WILLINGNESS = "src/glocal_agent/src/willingness.cpp"


def check(*args):
    r = subprocess.run(["/usr/bin/python3", CHECK] + list(args), cwd=ROOT, stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, text=True, stdin=subprocess.DEVNULL)
    return r.returncode, r.stdout


def manifests_containing(text):
    """The names of the manifest's mutants whose file holds `text`, read as plain text (the oracle
    the tool's own YAML reading is checked against)."""
    folder = os.path.join(ROOT, "test", "mutants")
    names = []
    for f in sorted(os.listdir(folder)):
        if re.match(r"\d+_\w+\.yaml$", f):
            with open(os.path.join(folder, f)) as mutant:
                if text in mutant.read():
                    names.append(f[:-len(".yaml")])
    return names


def fake(name, file, tests=("_gtest_x",), test_files=()):
    return {"name": name, "manifest": "test/mutants/%s.yaml" % name, "tests": list(tests), "test_files": list(test_files),
            "edits": [{"file": file, "anchor": "a\n", "replacement": "b\n"}]}


class Manifest(unittest.TestCase):
    def test_every_mutant_applies_to_the_tree(self):
        rc, out = check("--stale")
        self.assertEqual(rc, 0, out)
        count = len(manifests_containing(""))
        self.assertIn("the %d mutants" % count, out)

    def copy_mutant(self, tmp, name, anchor_edit):
        src = os.path.join(ROOT, "test", "mutants", name + ".yaml")
        with open(src) as f:
            text = f.read()
        with open(os.path.join(tmp, name + ".yaml"), "w") as f:
            f.write(anchor_edit(text))

    def test_a_missing_anchor_fails_naming_the_mutant(self):
        with tempfile.TemporaryDirectory() as tmp:
            self.copy_mutant(tmp, "01_willingness_sign", lambda t: t.replace(": -1.0;\n  replacement", ": -7.0;\n  replacement", 1))
            rc, out = check("--mutants", tmp, "--stale")
        self.assertEqual(rc, 1, out)
        self.assertIn("STALE mutant 01_willingness_sign", out)
        self.assertIn("occurs 0 times", out)
        self.assertIn(WILLINGNESS, out)

    def test_an_anchor_found_twice_fails(self):
        with tempfile.TemporaryDirectory() as tmp:
            with open(os.path.join(tmp, "99_twice.yaml"), "w") as f:
                # "}\n" closes many blocks of the file: not one place.
                f.write("rule: r\ntests: [x]\nedits:\n- file: %s\n  anchor: \"}\\n\"\n  replacement: \"\"\n" % WILLINGNESS)
            rc, out = check("--mutants", tmp, "--stale")
        self.assertEqual(rc, 1, out)
        self.assertRegex(out, r"STALE mutant 99_twice .*occurs [2-9]\d* times")

    def test_a_malformed_mutant_names_file_and_field(self):
        with tempfile.TemporaryDirectory() as tmp:
            with open(os.path.join(tmp, "98_bad.yaml"), "w") as f:
                f.write("rule: r\ntests: []\nedits: []\n")
            rc, out = check("--mutants", tmp, "--stale")
        self.assertNotEqual(rc, 0)
        self.assertIn("98_bad.yaml: 'tests' must be a non-empty list", out)

    def test_line_aligned_occurrences(self):
        self.assertEqual(manifest.occurrences("x = 1;\nyx = 1;\n", "x = 1;\n"), 1)
        self.assertEqual(manifest.occurrences("  a\n  a\n", "  a\n"), 2)
        self.assertEqual(manifest.replace_once("p\nq\nr\n", "q\n", "Q\nQ\n"), "p\nQ\nQ\nr\n")

    def test_the_file_is_restored_after_a_failure(self):
        with tempfile.TemporaryDirectory() as tmp:
            os.makedirs(os.path.join(tmp, "src"))
            path = os.path.join(tmp, "src", "f.cpp")
            with open(path, "w") as f:
                f.write("int f() {\n  return 1;\n}\n")
            m = {"name": "t", "path": "t", "edits": [{"file": "src/f.cpp", "anchor": "  return 1;\n",
                                                         "replacement": "  return 2;\n"}]}
            with self.assertRaises(RuntimeError):
                with manifest.Applied(tmp, m):
                    with open(path) as f:
                        self.assertIn("return 2;", f.read())
                    raise RuntimeError("a build that blew up")
            with open(path) as f:
                self.assertEqual(f.read(), "int f() {\n  return 1;\n}\n")


class Selection(unittest.TestCase):
    MUTANTS = [fake("01_a", "src/p/a.cpp"), fake("02_b", "src/p/b.cpp", tests=("rostest_y",)),
               fake("03_c", "src/q/c.cpp", test_files=("test/scripts/helper.py",))] + \
              [fake("%02d_r" % k, "src/r/r%d.cpp" % k) for k in range(4, 30)]
    TESTS = {"_ctest_p_gtest_x": {"src/p/test/"}, "rostest_y": {"test/y.test"}}

    def test_a_changed_rule_file_picks_its_mutants_only(self):
        picked, _ = selection.select(self.MUTANTS, {"src/p/b.cpp"}, self.TESTS, "c0ffee", {}, 0)
        self.assertEqual([m["name"] for m in picked], ["02_b"])

    def test_a_changed_test_picks_the_mutants_it_must_kill(self):
        picked, _ = selection.select(self.MUTANTS, {"src/p/test/test_x.cpp"}, self.TESTS, "c0ffee", {}, 0)
        # every fake mutant but 02_b names the gtest x, whose sources are src/p/test/
        self.assertEqual(len(picked), len(self.MUTANTS) - 1)
        picked, _ = selection.select(self.MUTANTS, {"test/y.test"}, self.TESTS, "c0ffee", {}, 0)
        self.assertEqual([m["name"] for m in picked], ["02_b"])
        picked, _ = selection.select(self.MUTANTS, {"test/scripts/helper.py"}, self.TESTS, "c0ffee", {}, 0)
        self.assertEqual([m["name"] for m in picked], ["03_c"])
        picked, _ = selection.select(self.MUTANTS, {"test/mutants/05_r.yaml"}, self.TESTS, "c0ffee", {}, 0)
        self.assertEqual([m["name"] for m in picked], ["05_r"])

    def test_the_sample_fills_the_budget_and_follows_the_commit(self):
        seconds = {m["name"]: 10.0 for m in self.MUTANTS}
        seconds["02_b"] = 100.0  # the changed one: 100 of the 165 s
        picked, sample = selection.select(self.MUTANTS, {"src/p/b.cpp"}, self.TESTS, "aaaa", seconds, 165)
        self.assertEqual(len(sample), 6)  # 65 s left, 10 s each
        self.assertNotIn("02_b", [m["name"] for m in sample])
        again = selection.select(self.MUTANTS, {"src/p/b.cpp"}, self.TESTS, "aaaa", seconds, 165)[1]
        self.assertEqual(sample, again)
        other = selection.select(self.MUTANTS, {"src/p/b.cpp"}, self.TESTS, "bbbb", seconds, 165)[1]
        self.assertNotEqual([m["name"] for m in sample], [m["name"] for m in other])

    def test_a_mutant_too_long_for_what_is_left_is_passed_over(self):
        seconds = {m["name"]: 10.0 for m in self.MUTANTS}
        order = selection.sample_order(self.MUTANTS, "abc")
        seconds[order[0]["name"]] = 1000.0
        _, sample = selection.select(self.MUTANTS, set(), self.TESTS, "abc", seconds, 50)
        self.assertEqual([m["name"] for m in sample], [m["name"] for m in order[1:6]])

    def test_the_cli_lists_what_a_changed_file_selects(self):
        # The oracle: the manifest files that name willingness.cpp, read as plain text.
        expected = manifests_containing("file: %s\n" % WILLINGNESS)
        self.assertGreaterEqual(len(expected), 5)
        rc, out = check("--budget-s", "1", "--select", "--changed", WILLINGNESS)
        self.assertEqual(rc, 0, out)
        self.assertEqual(sorted(re.findall(r"^changed  (\S+)$", out, re.M)), expected)
        self.assertEqual(re.findall(r"^sampled", out, re.M), [])  # no time left for a sample


class ScratchCopy(unittest.TestCase):
    """The scratch tree is the tree as git knows it: glocal_bringup's launch/ and config/ stay
    links (relative, so into the scratch tree's own folders), or every rostest there would miss
    its launch file and count as a kill."""

    def test_links_are_copied_as_links(self):
        from mutation import workspace
        with tempfile.TemporaryDirectory() as scratch:
            workspace.copy(ROOT, scratch)
            for link in ("src/glocal_bringup/launch", "src/glocal_bringup/config", "scripts/machines_launch.py"):
                self.assertTrue(os.path.islink(os.path.join(scratch, link)), link)
                self.assertEqual(os.readlink(os.path.join(scratch, link)), os.readlink(os.path.join(ROOT, link)))
            self.assertTrue(os.path.isfile(os.path.join(scratch, "src/glocal_bringup/launch/benchmark.launch")))
            workspace.copy(ROOT, scratch)  # a second copy over the first keeps them
            self.assertTrue(os.path.isfile(os.path.join(scratch, "src/glocal_bringup/config/planner.yaml")))


class FilesOfTests(unittest.TestCase):
    """What a change to a test's own files selects, read from this tree's real ctest entries."""

    @classmethod
    def setUpClass(cls):
        from mutation import workspace
        cls.files = {n: workspace.files_of_test(ROOT, c) for n, c in workspace.test_commands(os.path.join(ROOT, "build")).items()}

    def test_a_gtest_is_its_package_test_folder(self):
        self.assertEqual(self.files["_ctest_glocal_planner_gtest_glocal_planner_test"], {"src/glocal_planner/test/"})

    def test_a_rostest_is_its_test_file_its_scripts_and_what_it_includes(self):
        files = self.files["_ctest_glocal_system_tests_rostest_mission_failures__approach_glocal__failures_2.test"]
        # $(dirname)/params/... : the overlay it passes to the launch
        self.assertEqual(files, {"test/mission_failures.test", "test/scripts/mission_checker.py", "launch/benchmark.launch",
                                 "test/params/patient_replies.yaml"})
        self.assertIn("test/scripts/lock_tester.py", self.files["_ctest_glocal_system_tests_rostest_locks.test"])
        # $(find glocal_bringup)/config/... through the package's link to the top-level config/
        self.assertIn("config/system.yaml", self.files["_ctest_glocal_system_tests_rostest_locks.test"])

    def test_a_script_test_is_its_script_and_arguments(self):
        self.assertEqual(self.files["glocal_fault_agent_hang_glocal"], {"test/scripts/test_faults.py", "launch/benchmark.launch"})

    def test_a_changed_gtest_source_selects_the_mutants_it_must_kill(self):
        rc, out = check("--budget-s", "1", "--select", "--changed", "src/glocal_planner/test/test_precedence.cpp")
        self.assertEqual(rc, 0, out)
        picked = set(re.findall(r"^changed  (\S+)$", out, re.M))
        expected = manifests_containing("_ctest_glocal_planner_gtest_glocal_planner_test")
        self.assertGreaterEqual(len(expected), 10)
        self.assertEqual(picked, set(expected))


class Generator(unittest.TestCase):
    SNIPPET = [
        'int f(int a, int b) {\n',
        '  if (a < b) return 2;  // a < b in a comment\n',
        '  const char* s = "x == y";\n',
        '  #define N 3\n',
        '  count = a + 1;\n',
        '  /* b >= a */ pub.publish(msg);\n',
        '  std::vector<int> v;\n',
        '  double d = 0.5 * 1e3;\n',
        '  return a;\n',
        '}\n',
    ]

    def mutants_of(self, n):
        code = generate.mask(self.SNIPPET)[n]
        return generate.line_mutants(code, self.SNIPPET[n])

    def test_operators_by_hand(self):
        line1 = sorted(self.mutants_of(1))
        self.assertEqual(line1, sorted([
            ("rel", "  if (a <= b) return 2;  // a < b in a comment\n"),
            ("const", "  if (a < b) return 3;  // a < b in a comment\n"),
            ("const", "  if (a < b) return 1;  // a < b in a comment\n"),
            ("negate", "  if (!(a < b)) return 2;  // a < b in a comment\n"),
        ]))  # a return after `if (...)` is no statement of its own: not deleted

    def test_literals_comments_and_preprocessor_are_left_alone(self):
        self.assertEqual(self.mutants_of(2), [])       # the == is inside a string
        self.assertEqual(self.mutants_of(3), [])       # preprocessor
        self.assertEqual(self.mutants_of(6), [])       # template brackets are no operators
        self.assertEqual(self.mutants_of(7), [])       # floating-point literals are not integers

    def test_deletions(self):
        self.assertEqual(sorted(op for op, _ in self.mutants_of(4)), ["const", "const", "delete"])
        self.assertEqual(self.mutants_of(5), [("delete", "\n")])
        self.assertEqual(self.mutants_of(8), [("delete", "\n")])

    def test_ids_are_unique_over_the_tree(self):
        ids = [c["id"] for c in generate.candidates(ROOT)]
        self.assertEqual(len(set(ids)), len(ids))

    def test_candidates_of_a_tree_file_change_one_line(self):
        cands = generate.candidates(ROOT, WILLINGNESS)
        self.assertTrue(cands)
        self.assertEqual(len({c["id"] for c in cands}), len(cands))
        with open(os.path.join(ROOT, WILLINGNESS)) as f:
            lines = f.read().splitlines()
        for c in cands:
            self.assertEqual(lines[c["line"] - 1], c["original"])
            self.assertNotEqual(c["original"], c["mutated"])


if __name__ == "__main__":
    unittest.main(verbosity=2)
