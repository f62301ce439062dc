#!/usr/bin/python3
"""Mutation check: do the tests catch the bugs they exist for?

Each file test/mutants/NN_name.patch is one deliberate bug in a rule of the paper or an invariant
of the system (a small unified diff), with a header naming the rule and the ctest entries that
must catch it:

    Mutant: willingness_sign
    Rule: eq. 4: an agent without the task's capability is unwilling (w = -1)
    Tests: _ctest_glocal_agent_gtest_glocal_agent_test [more ctest names or regexes]

The check copies the workspace (the files git knows) into a scratch folder, builds it once and
runs every named test once unmutated (they must all pass, or nothing would be learnt); then, for
each mutant: apply the patch, rebuild incrementally, run the named tests (ctest -R),
revert. A mutant is *killed* when at least one of its tests fails, *survived* when all pass, and
*broken* when it does not apply or does not compile (the patch must then be brought up to date
with the code). Prints a table and exits 1 unless every mutant was killed.

  scripts/mutation_check.py                 # every mutant (about half an hour on 2 cores)
  scripts/mutation_check.py --only 01,eq5   # mutants whose file name contains one of these
  scripts/mutation_check.py --list          # the mutants and their tests, nothing run
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
MUTANTS = os.path.join(ROOT, "test", "mutants")


def read_mutant(path):
    header, rule, tests = os.path.basename(path)[:-len(".patch")], "", []
    with open(path) as f:
        for line in f:
            if line.startswith("--- "):
                break
            if line.startswith("Rule:"):
                rule = line[len("Rule:"):].strip()
            elif line.startswith("Tests:"):
                tests = line[len("Tests:"):].split()
    if not tests:
        raise SystemExit("mutation_check: %s names no tests (a 'Tests:' line)" % path)
    return {"name": header, "path": path, "rule": rule, "tests": tests}


def run(cmd, cwd, env=None, timeout=None):
    return subprocess.run(cmd, cwd=cwd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                          timeout=timeout, stdin=subprocess.DEVNULL)


def copy_workspace(scratch):
    files = run(["git", "ls-files", "-co", "--exclude-standard", "-z"], ROOT).stdout.split("\0")
    for rel in filter(None, files):
        src = os.path.join(ROOT, rel)
        if not os.path.isfile(src) or rel.startswith("results/"):
            continue
        dst = os.path.join(scratch, rel)
        os.makedirs(os.path.dirname(dst), exist_ok=True)
        if os.path.exists(dst):
            with open(src, "rb") as a, open(dst, "rb") as b:
                if a.read() == b.read():
                    continue  # keep its time stamp: a reverted mutant's file is newer than its object
        shutil.copyfile(src, dst)  # a fresh time stamp, so make rebuilds what changed
        shutil.copymode(src, dst)


def build(scratch, jobs, log):
    env = dict(os.environ, SKIP_INSTALL="1", JOBS=str(jobs))
    env["PATH"] = "/usr/bin:" + env.get("PATH", "")
    r = run(["bash", "scripts/setup.sh"], scratch, env)
    if r.returncode == 0:
        r = run(["cmake", "--build", "build", "--target", "tests", "--", "-j%d" % jobs], scratch, env)
    log.write(r.stdout)
    return r.returncode == 0, r.stdout


def ctest(scratch, tests, timeout):
    """Runs the ctest entries matching any of `tests`; returns (names run, names failed, output)."""
    regex = "|".join(tests)  # CMake regexes allow few groups: plain alternatives
    cmd = "source devel/setup.bash >/dev/null && cd build && ctest --output-on-failure --timeout %d -R %s" % (
        timeout, "'" + regex.replace("'", "") + "'")
    env = dict(os.environ)
    env["PATH"] = "/usr/bin:" + env.get("PATH", "")
    r = run(["bash", "-c", cmd], scratch, env)
    ran = re.findall(r"Test\s+#\d+: (\S+) \.", r.stdout)
    failed = re.findall(r"^\s*\d+ - (\S+) \(", r.stdout, re.M)
    return ran, failed, r.stdout


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--only", default="", help="comma-separated parts of mutant file names to run")
    ap.add_argument("--list", action="store_true", help="list the mutants and their tests, run nothing")
    ap.add_argument("--scratch", default="", help="scratch folder (default: a new temporary one, removed after)")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 2, help="build jobs")
    ap.add_argument("--test-timeout", type=int, default=300, help="seconds per ctest entry")
    ap.add_argument("--log", default="", help="write every build and test output here")
    args = ap.parse_args()

    mutants = [read_mutant(os.path.join(MUTANTS, f)) for f in sorted(os.listdir(MUTANTS)) if f.endswith(".patch")]
    if args.only:
        parts = [p for p in args.only.split(",") if p]
        mutants = [m for m in mutants if any(p in m["name"] for p in parts)]
    if not mutants:
        raise SystemExit("mutation_check: no mutant selected")
    if args.list:
        for m in mutants:
            print("%-44s %s\n%44s tests: %s" % (m["name"], m["rule"], "", " ".join(m["tests"])))
        return 0

    scratch = args.scratch or tempfile.mkdtemp(prefix="glocal_mutation_")
    log = open(args.log, "w") if args.log else open(os.devnull, "w")
    started = time.time()
    print("mutation_check: %d mutants; building a scratch copy in %s" % (len(mutants), scratch), flush=True)
    copy_workspace(scratch)
    ok, out = build(scratch, args.jobs, log)
    if not ok:
        print(out[-3000:])
        raise SystemExit("mutation_check: the unmutated workspace does not build")

    # A mutant only counts as killed if its tests pass without it: run them all once first.
    every_test = sorted({t for m in mutants for t in m["tests"]})
    ran, failed, out = ctest(scratch, every_test, args.test_timeout)
    log.write(out)
    if failed or not ran:
        print(out[-3000:])
        raise SystemExit("mutation_check: without any mutant these tests already fail: %s" % ", ".join(failed or every_test))
    print("mutation_check: the %d tests the mutants name pass unmutated (%.0f s)" % (len(ran), time.time() - started),
          flush=True)

    rows = []
    for k, m in enumerate(mutants, 1):
        t0 = time.time()
        patch = ["patch", "-p1", "--forward", "--no-backup-if-mismatch", "-i", m["path"]]
        applied = run(patch + ["--dry-run"], scratch)
        if applied.returncode != 0:
            rows.append((m, "broken", "patch does not apply: " + applied.stdout.strip().splitlines()[-1], 0.0))
        else:
            run(patch, scratch)
            try:
                ok, out = build(scratch, args.jobs, log)
                if not ok:
                    errors = [x for x in out.splitlines() if "error" in x] or ["build failed"]
                    rows.append((m, "broken", "does not compile: " + errors[0].strip()[:120], time.time() - t0))
                else:
                    ran, failed, out = ctest(scratch, m["tests"], args.test_timeout)
                    log.write(out)
                    if not ran:
                        rows.append((m, "broken", "no ctest entry matches " + " ".join(m["tests"]), time.time() - t0))
                    elif failed:
                        # The gtest cases that failed, where the killer is a gtest suite.
                        cases = list(dict.fromkeys(re.findall(r"^\[  FAILED  \] (\w+\.\w+) \(", out, re.M)))
                        detail = " [%s%s]" % (", ".join(cases[:3]), ", ..." if len(cases) > 3 else "") if cases else ""
                        rows.append((m, "killed", ", ".join(failed) + detail, time.time() - t0))
                    else:
                        rows.append((m, "survived", "passed: " + ", ".join(ran), time.time() - t0))
            finally:
                run(patch + ["--reverse"], scratch)
        m_, status, why, secs = rows[-1]
        print("[%2d/%d] %-8s %-42s %5.0f s  %s" % (k, len(mutants), status, m["name"], secs, why), flush=True)

    build(scratch, args.jobs, log)  # leave the scratch copy built unmutated, for a later --scratch run
    killed = sum(r[1] == "killed" for r in rows)
    print("\n| mutant | rule | result | killed by |")
    print("|---|---|---|---|")
    for m, status, why, _ in rows:
        short = re.sub(r"_ctest_glocal_(system_tests_rostest_)?", "", why).replace("_gtest_", ": ") if status == "killed" else why
        print("| %s | %s | %s | %s |" % (m["name"], m["rule"], status, short))
    print("\nmutation_check: %d of %d mutants killed, %d survived, %d broken (%.0f s)" % (
        killed, len(rows), sum(r[1] == "survived" for r in rows), sum(r[1] == "broken" for r in rows),
        time.time() - started))
    # The plain closing line CI reads: killed mutants count as passed checks.
    print("%d passed, %d failed" % (killed, len(rows) - killed))
    if not args.scratch:
        shutil.rmtree(scratch, ignore_errors=True)
    return 0 if killed == len(rows) else 1


if __name__ == "__main__":
    sys.exit(main())
