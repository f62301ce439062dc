#!/usr/bin/python3
"""Mutation check: do the tests catch the bugs they exist for? (docs/testing.md)

Each file test/mutants/NN_name.yaml is one deliberate bug in a rule of the paper or an invariant
of the system: the rule, the ctest entries that must catch it, and its edits (an anchor text that
must occur exactly once in a file, and its replacement). A mutant is *killed* when one of its tests
fails, *survived* when all pass, *broken* when it does not compile; a mutant whose anchor occurs
zero or several times is *stale* and fails the check before anything is built.

The check copies the workspace into a scratch tree (build-mutation/ws, kept between runs), builds
it, runs the named tests unmutated (they must pass), then for each mutant: write it, rebuild
incrementally, run its tests, restore the file. Exit 1 unless every mutant run was killed.

  scripts/mutation_check.py                  # the full check: every mutant; when all are killed on
                                             # a committed tree, records the commit and timings in
                                             # test/mutants/full_check.yaml
  scripts/mutation_check.py --budget-s 600   # the bounded check CI runs: the mutants whose files
                                             # changed since that commit (newest first), then a
                                             # sample of the rest drawn from HEAD's hash, until the
                                             # budget is spent
  scripts/mutation_check.py --budget-s 600 --select   # what the bounded check would run, nothing run
  scripts/mutation_check.py --only 01,eq5    # mutants whose name contains one of these
  scripts/mutation_check.py --stale          # only check that every anchor occurs exactly once
  scripts/mutation_check.py --list           # the mutants, their rules and tests
  scripts/mutation_check.py --generate --budget-s 3600 [--seed 1] [--files 'src/glocal_core/*']
                                             # the generated operator sweep (mutation/generate.py):
                                             # resumable, results in test/mutants/generated/
  scripts/mutation_check.py --generate --report   # only rewrite the sweep's report.md
"""
import argparse
import datetime
import os
import re
import signal
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, HERE)

import yaml  # noqa: E402

from mutation import generate, manifest, selection, sweep, workspace  # noqa: E402

MUTANTS = os.path.join(ROOT, "test", "mutants")
RECORD = os.path.join(MUTANTS, "full_check.yaml")
DEFAULT_SCRATCH = os.path.join(ROOT, "build-mutation", "ws")
GENERATED = os.path.join(MUTANTS, "generated")


def parse_args(argv):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--only", default="", help="comma-separated parts of mutant names to run")
    ap.add_argument("--budget-s", type=float, default=None,
                    help="bounded check: seconds for the whole check (changed mutants always run; the sample fills the rest)")
    ap.add_argument("--select", action="store_true", help="with --budget-s: print the selection, run nothing")
    ap.add_argument("--since", default="", help="the commit changes are counted from (default: the recorded full check)")
    ap.add_argument("--changed", nargs="*", default=None,
                    help="count exactly these files as changed (instead of git's diff since the full check)")
    ap.add_argument("--commit", default="", help="the commit whose hash draws the sample (default: HEAD)")
    ap.add_argument("--assume-baseline", action="store_true",
                    help="skip the unmutated run of the named tests (the caller has just run every ctest entry on this tree)")
    ap.add_argument("--stale", action="store_true", help="only check every mutant's anchors against the tree")
    ap.add_argument("--list", action="store_true", help="list the mutants, their rules and tests, run nothing")
    ap.add_argument("--mutants", default=MUTANTS, help="the manifest folder (default: test/mutants)")
    ap.add_argument("--scratch", default=DEFAULT_SCRATCH, help="scratch workspace (default: build-mutation/ws)")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 2, help="build jobs")
    ap.add_argument("--test-timeout", type=int, default=None,
                    help="seconds per ctest entry (default 300; 120 for --generate, whose tests take under a minute "
                         "unmutated: a mutant that hangs one is killed by the timeout)")
    ap.add_argument("--log", default="", help="write every build and test output here")
    gen = ap.add_argument_group("the generated sweep")
    gen.add_argument("--generate", action="store_true", help="run the generated operator sweep (outside CI)")
    gen.add_argument("--seed", type=int, default=1, help="the sweep's order (default 1)")
    gen.add_argument("--files", default="", help="comma-separated globs of the source files to mutate (default: all)")
    gen.add_argument("--limit", type=int, default=0, help="at most this many mutants in this call (0: no limit)")
    gen.add_argument("--results", default=os.path.join(GENERATED, "results.jsonl"), help="the results file (resumed)")
    gen.add_argument("--retry-survivors", action="store_true", help="with --generate: judge the survivors again")
    gen.add_argument("--report", action="store_true", help="with --generate: only write report.md from the results")
    gen.add_argument("--count", action="store_true", help="with --generate: count the candidates by operator, run nothing")
    args = ap.parse_args(argv)
    if args.test_timeout is None:
        args.test_timeout = 120 if args.generate else 300
    if args.budget_s is not None and args.budget_s <= 0:
        ap.error("--budget-s must be > 0 seconds, got %g" % args.budget_s)
    if (args.report or args.count or args.retry_survivors) and not args.generate:
        ap.error("--report, --count and --retry-survivors go with --generate")
    if args.limit < 0:
        ap.error("--limit must be >= 0, got %d" % args.limit)
    if args.select and args.budget_s is None:
        ap.error("--select goes with --budget-s")
    if args.jobs < 1:
        ap.error("--jobs must be >= 1, got %d" % args.jobs)
    return args


def load_mutants(directory):
    try:
        mutants = manifest.load(directory)
    except manifest.ManifestError as e:
        raise SystemExit("mutation_check: %s" % e)
    for m in mutants:
        m["manifest"] = os.path.relpath(m["path"], ROOT)
    return mutants


def read_record():
    if not os.path.exists(RECORD):
        return {}
    with open(RECORD) as f:
        return yaml.safe_load(f) or {}


def tests_files():
    """{ctest name: files it runs}, from the main build tree (configured by scripts/setup.sh)."""
    build = os.path.join(ROOT, "build")
    if not os.path.exists(os.path.join(build, "CTestTestfile.cmake")):
        raise SystemExit("mutation_check: %s is not configured: run scripts/setup.sh first" % build)
    return {name: workspace.files_of_test(ROOT, cmd) for name, cmd in workspace.test_commands(build).items()}


def bounded_selection(mutants, args, record):
    since = args.since or record.get("commit", "")
    if args.changed is not None:
        changed, origin = set(args.changed), "the files given"
    else:
        if not since:
            raise SystemExit("mutation_check: no full check is recorded in %s: run the full check "
                             "(scripts/mutation_check.py) or name --since" % os.path.relpath(RECORD, ROOT))
        try:
            changed = selection.changed_files(ROOT, since)
        except RuntimeError as e:
            raise SystemExit("mutation_check: cannot diff against the recorded full check %s (%s): "
                             "run the full check to record a commit of this history" % (since, e))
        origin = "since %s" % since[:12]
    commit = args.commit or selection.git(ROOT, "rev-parse", "HEAD").strip()
    seconds = {k: float(v) for k, v in (record.get("seconds") or {}).items()}
    # The scratch build and (unless the caller vouches for it) the unmutated test run come out of
    # the budget first.
    overhead = float(record.get("build_s", 120.0))
    if not args.assume_baseline:
        overhead += float(record.get("baseline_s", record.get("overhead_s", 300.0)))
    picked, sample = selection.select(mutants, changed, tests_files(), commit, seconds,
                                      args.budget_s - overhead)
    print("mutation_check: %d files changed %s; %d mutants follow them, %d sampled from %s (budget %.0f s, "
          "estimated %.0f s)" % (len(changed), origin, len(picked), len(sample), commit[:12], args.budget_s, overhead +
                                 selection.estimate(picked + sample, seconds)),
          flush=True)
    # Newest first (mutants are numbered in the order they were written): when the budget cannot
    # hold every mutant of the changed files, the work of the latest changes is checked.
    picked.sort(key=lambda m: -int(m["name"].split("_", 1)[0]) if m["name"].split("_", 1)[0].isdigit() else 0)
    return picked, sample


def list_mutants(mutants, record):
    results = record.get("results") or {}
    for m in mutants:
        files = sorted({e["file"] for e in m["edits"]})
        print("%s\n    rule:  %s\n    edits: %s\n    tests: %s\n    last full check: %s" % (
            m["name"], m["rule"], " ".join(files), " ".join(m["tests"]), results.get(m["name"], "not run")))


def try_mutant(m, args, log):
    """Returns (status, detail)."""
    with manifest.Applied(args.scratch, m):
        ok, out = workspace.build(args.scratch, args.jobs, log)
        if not ok:
            return "broken", "does not compile: " + workspace.compile_errors(out)[0][:120]
        ran, failed, out = workspace.ctest(args.scratch, m["tests"], args.test_timeout)
        log.write(out)
    if not ran:
        return "broken", "no ctest entry matches " + " ".join(m["tests"])
    if failed:
        cases = workspace.failed_cases(out)
        detail = " [%s%s]" % (", ".join(cases[:3]), ", ..." if len(cases) > 3 else "") if cases else ""
        return "killed", ", ".join(failed) + detail
    return "survived", "passed: " + ", ".join(ran)


def prepare_scratch(args, tests, log):
    """Copies, configures and builds the scratch tree, then runs `tests` unmutated (unless
    --assume-baseline); returns (seconds of the build, seconds of the unmutated run)."""
    started = time.time()
    args.lock = workspace.lock(args.scratch)
    if os.path.realpath(args.scratch).startswith(os.path.realpath(ROOT) + os.sep):
        # The main tree's package crawl must not find the scratch copy's packages.
        open(os.path.join(os.path.dirname(os.path.realpath(args.scratch)), "CATKIN_IGNORE"), "w").close()
    workspace.copy(ROOT, args.scratch)
    ok, out = workspace.configure(ROOT, args.scratch, log)
    if ok:
        ok, out = workspace.build(args.scratch, args.jobs, log)
    if not ok:
        print(out[-3000:])
        raise SystemExit("mutation_check: the unmutated workspace does not build")
    built = time.time() - started
    print("mutation_check: scratch tree built in %.0f s" % built, flush=True)
    if args.assume_baseline:
        return built, 0.0
    # A mutant only counts as killed if its tests pass without it.
    ran, failed, out = workspace.ctest(args.scratch, tests, args.test_timeout)
    log.write(out)
    if failed or not ran:
        print(out[-3000:])
        raise SystemExit("mutation_check: without any mutant these tests already fail: %s" % ", ".join(failed or tests))
    print("mutation_check: the %d tests the mutants name pass unmutated (%.0f s)" % (len(ran), time.time() - started),
          flush=True)
    return built, time.time() - started - built


def tree_is_clean():
    status = selection.git(ROOT, "status", "--porcelain").splitlines()
    return all(line[3:] == os.path.relpath(RECORD, ROOT) for line in status)


def write_record(commit, rows, minutes, build_s, baseline_s):
    doc = {
        "commit": commit,
        "date": datetime.date.today().isoformat(),
        "mutants": len(rows),
        "killed": sum(r[1] == "killed" for r in rows),
        "minutes": round(minutes, 1),
        "build_s": round(build_s),        # copy, configure and build of the scratch tree
        "baseline_s": round(baseline_s),  # the named tests, unmutated
        "seconds": {m["name"]: round(secs, 1) for m, _, _, secs in rows},
        "results": {m["name"]: "%s: %s" % (status, why) for m, status, why, _ in rows},
    }
    with open(RECORD, "w") as f:
        f.write("# Written by the full mutation check (scripts/mutation_check.py with no budget) when every\n"
                "# mutant was killed on a committed tree: the bounded check counts changes from `commit`\n"
                "# and fills its budget with `seconds`.\n")
        yaml.safe_dump(doc, f, sort_keys=False, width=200)


def print_table(rows):
    print("\n| mutant | rule | result | killed by |")
    print("|---|---|---|---|")
    for m, status, why, _ in rows:
        short = re.sub(r"_ctest_glocal_(system_tests_rostest_)?", "", why).replace("_gtest_", ": ") \
            if status == "killed" else why
        print("| %s | %s | %s | %s |" % (m["name"], m["rule"], status, short))


def generated_sweep(args, hand_mutants):
    equivalent = sweep.read_equivalent(os.path.join(GENERATED, "equivalent.yaml"))
    if args.count:
        cands = generate.candidates(ROOT, args.files)
        by_op = {op: sum(c["op"] == op for c in cands) for op in generate.OPERATORS}
        print("mutation_check --generate: %d candidates (%s)" % (len(cands), ", ".join("%s %d" % kv for kv in by_op.items())))
        return 0
    if not args.report:
        log = open(args.log, "w") if args.log else open(os.devnull, "w")
        results = sweep.run(ROOT, args.scratch, hand_mutants, args, log,
                            lambda: prepare_scratch(args, ["_gtest_"], log), equivalent)
    else:
        results = sweep.read_results(args.results)
    # Only the files the sweep mutates count (a file excluded since, like the fuzzer, drops out); a
    # result whose line has changed or gone since is no longer a result about the code.
    files = set(generate.source_files(ROOT))
    current = {c["id"] for c in generate.candidates(ROOT)}
    results = {i: (r if i in current else dict(r, status="gone")) for i, r in results.items() if r["file"] in files}
    first = {i: r for i, r in sweep.read_results(args.results, first=True).items() if r["file"] in files}
    counts = sweep.report(results, first, equivalent,
                          os.path.join(os.path.dirname(args.results), "report.md"), args.seed)
    print("mutation_check --generate: %d killed, %d survived, %d equivalent, %d stillborn: score %s" % (
        counts["killed"], counts["survived"], counts["equivalent"], counts["stillborn"], sweep.percent(counts)))
    return 0


def main(argv=None):
    # A SIGTERM unwinds like Ctrl-C, so the mutant's files are restored before the process ends.
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(143))
    args = parse_args(argv if argv is not None else sys.argv[1:])
    mutants = load_mutants(args.mutants)
    record = read_record()
    if args.generate:
        return generated_sweep(args, mutants)
    if args.list:
        list_mutants(mutants, record)
        return 0
    problems = manifest.stale(ROOT, mutants)
    if problems:
        for p in problems:
            print("mutation_check: STALE %s" % p)
        print("mutation_check: %d of %d mutants are stale: a stale mutant is a broken test" % (len(problems), len(mutants)))
        return 1
    if args.stale:
        print("mutation_check: every anchor of the %d mutants occurs exactly once" % len(mutants))
        return 0

    full = not args.only and args.budget_s is None
    sampled = []
    if args.only:
        parts = [p for p in args.only.split(",") if p]
        mutants = [m for m in mutants if any(p in m["name"] for p in parts)]
    if args.budget_s is not None:
        picked, sampled = bounded_selection(mutants, args, record)
        if args.select:
            for m in picked:
                print("changed  %s" % m["name"])
            for m in sampled:
                print("sampled  %s" % m["name"])
            return 0
        mutants = picked + sampled
    if not mutants:
        raise SystemExit("mutation_check: no mutant selected")

    started = time.time()
    # What is checked is the tree as it is now: the commit to record, if it is clean.
    commit = selection.git(ROOT, "rev-parse", "HEAD").strip()
    clean = tree_is_clean()
    log = open(args.log, "w") if args.log else open(os.devnull, "w")
    print("mutation_check: %d mutants; scratch tree %s" % (len(mutants), args.scratch), flush=True)
    build_s, baseline_s = prepare_scratch(args, sorted({t for m in mutants for t in m["tests"]}), log)

    rows = []
    for k, m in enumerate(mutants, 1):
        # The budget bounds every mutant run, those of changed files too (newest first: see
        # bounded()); what it leaves out, the full check runs.
        if args.budget_s is not None and time.time() - started > args.budget_s:
            print("[%2d/%d] %-8s %s: the budget of %.0f s is spent" % (k, len(mutants), "not run", m["name"], args.budget_s))
            continue
        t0 = time.time()
        status, why = try_mutant(m, args, log)
        rows.append((m, status, why, time.time() - t0))
        print("[%2d/%d] %-8s %-42s %5.0f s  %s" % (k, len(mutants), status, m["name"], rows[-1][3], why), flush=True)

    killed = sum(r[1] == "killed" for r in rows)
    print_table(rows)
    minutes = (time.time() - started) / 60
    print("\nmutation_check: %d of %d mutants killed, %d survived, %d broken (%.1f min)" % (
        killed, len(rows), sum(r[1] == "survived" for r in rows), sum(r[1] == "broken" for r in rows), minutes))
    if full and killed == len(rows):
        if clean:
            write_record(commit, rows, minutes, build_s, baseline_s)
            print("mutation_check: recorded the full check in %s: commit it" % os.path.relpath(RECORD, ROOT))
        else:
            print("mutation_check: the tree has uncommitted changes: the full check is not recorded")
    # The plain closing line CI reads: killed mutants count as passed checks.
    print("%d passed, %d failed" % (killed, len(rows) - killed))
    return 0 if killed == len(rows) else 1


if __name__ == "__main__":
    sys.exit(main())
