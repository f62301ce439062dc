"""Runs the generated sweep (generate.py) in the scratch workspace and writes its report.

Results go to a JSON-lines file, one line per mutant as soon as it is judged, so an interrupted
sweep loses nothing and the next call resumes after it (same seed, same order). With
--retry-survivors the survivors are judged again (after tests were added); the last line of an
id is its result, and the earlier ones stay as the history the "before" score is read from. Survivors that a
person has judged equivalent (no test could tell them apart: the behaviour is the same) are listed
with the reason in equivalent.yaml beside it; the report counts them apart.
"""
import collections
import fnmatch
import json
import os
import time

import yaml

from . import generate, manifest, workspace


def read_results(path, first=False):
    """{id: result}: the last line of each id (its current result), or with first=True the first."""
    results = {}
    if os.path.exists(path):
        with open(path) as f:
            for line in f:
                if line.strip():
                    r = json.loads(line)
                    if not (first and r["id"] in results):
                        results[r["id"]] = r
    return results


def read_equivalent(path):
    if not os.path.exists(path):
        return {}
    with open(path) as f:
        doc = yaml.safe_load(f) or {}
    if not isinstance(doc, dict) or not all(isinstance(v, str) and v.strip() for v in doc.values()):
        raise SystemExit("mutation_check: %s: must map a generated mutant's id to the reason it is equivalent" % path)
    return doc


def run(root, scratch, hand_mutants, args, log, prepare, equivalent=()):
    """Sweeps the candidates in the seed's order until the budget is spent; returns the results.
    With args.retry_survivors, judges again the survivors not judged equivalent."""
    results_path = args.results
    os.makedirs(os.path.dirname(os.path.abspath(results_path)), exist_ok=True)
    done = read_results(results_path)
    if args.retry_survivors:  # judged again (after new tests): the later line of an id is the one that counts
        again = {i for i, r in done.items() if r["status"] == "survived" and i not in equivalent}
        todo = [c for c in generate.ordered(generate.candidates(root, args.files), args.seed) if c["id"] in again]
    else:
        todo = [c for c in generate.ordered(generate.candidates(root, args.files), args.seed) if c["id"] not in done]
    if args.limit:
        todo = todo[:args.limit]
    print("mutation_check --generate: %d candidates to go (%d judged before, seed %d, budget %s)" % (
        len(todo), len(done), args.seed, "%.0f s" % args.budget_s if args.budget_s else "none"), flush=True)
    if not todo:
        return done
    started = time.time()
    prepare()
    with open(results_path, "a") as out:
        for k, c in enumerate(todo, 1):
            if args.budget_s and time.time() - started > args.budget_s:
                print("mutation_check --generate: the budget of %.0f s is spent; %d left for the next call" % (
                    args.budget_s, len(todo) - k + 1))
                break
            t0 = time.time()
            tests = generate.covering_tests(c["file"], hand_mutants)
            mutant = generate.as_manifest_mutant(c, tests)
            try:
                with manifest.Applied(scratch, mutant):
                    ok, text = workspace.build(scratch, args.jobs, log)
                    if not ok:
                        status, detail = "stillborn", workspace.compile_errors(text)[0][:160]
                    else:
                        ran, failed, text = workspace.ctest(scratch, tests, args.test_timeout)
                        log.write(text)
                        status = "killed" if failed else "survived"
                        detail = ", ".join(failed) if failed else "passed: %d entries" % len(ran)
            except manifest.ManifestError as e:  # the line is no longer in the file (edited since)
                status, detail = "stale", str(e)[:160]
            r = {k: v for k, v in c.items() if k not in ("before", "after")}
            r.update(status=status, detail=detail, tests=tests, seconds=round(time.time() - t0, 1))
            out.write(json.dumps(r) + "\n")
            out.flush()
            done[c["id"]] = r
            print("[%d/%d] %-9s %5.0f s  %s:%d %s" % (k, len(todo), status, r["seconds"], c["file"], c["line"], c["op"]),
                  flush=True)
    return done


CORE_NODES = ["src/*/src/*_node*.cpp", "src/*/src/*_main.cpp", "src/glocal_ros/*", "src/*/include/*/*_node*.h"]


def part_of(rel):
    return "nodes" if any(fnmatch.fnmatch(rel, p) for p in CORE_NODES) else "core libraries"


def percent(counts):
    """The score, killed / (killed + survived), of a Counter of statuses, as text."""
    judged = counts["killed"] + counts["survived"]
    return "%.1f %%" % (100.0 * counts["killed"] / judged) if judged else "-"


def judged(results, equivalent):
    rows = [dict(r) for r in results.values() if r["status"] not in ("stale", "gone")]
    for r in rows:
        if r["status"] == "survived" and r["id"] in equivalent:
            r["status"] = "equivalent"
    return rows


def report(results, first_results, equivalent, path, seed):
    """Writes the sweep's Markdown report: counts, score by part and package before the tests
    written for its survivors (each mutant's first result) and now, and every survivor."""
    rows = judged(results, equivalent)
    before = judged(first_results, equivalent)
    counts = collections.Counter(r["status"] for r in rows)
    lines = ["# Generated mutants: the sweep's report", "",
             "Written by `scripts/mutation_check.py --generate --report` from `results.jsonl` and",
             "`equivalent.yaml` (this folder); docs/testing.md explains the sweep. Score = killed / (killed +",
             "survived): mutants that do not compile (stillborn) and survivors judged equivalent are not counted.",
             "", "Seed %d; %d mutants judged: %d killed, %d survived, %d equivalent, %d stillborn." % (
                 seed, len(rows), counts["killed"], counts["survived"], counts["equivalent"], counts["stillborn"]), "",
             "| part | killed | survived | equivalent | stillborn | score before | score now |",
             "|---|---|---|---|---|---|---|"]

    def grouped(rs):
        groups = collections.defaultdict(list)
        for r in rs:
            groups[part_of(r["file"])].append(r)
            groups[r["file"].split("/")[1]].append(r)
            groups["all"].append(r)
        return groups

    def pct(rs):
        return percent(collections.Counter(r["status"] for r in rs))

    now, then = grouped(rows), grouped(before)
    order = ["core libraries", "nodes"] + sorted(k for k in now if k not in ("core libraries", "nodes", "all")) + ["all"]
    for name in order:
        c = collections.Counter(r["status"] for r in now.get(name, []))
        lines.append("| %s | %d | %d | %d | %d | %s | %s |" % (name, c["killed"], c["survived"], c["equivalent"],
                                                               c["stillborn"], pct(then.get(name, [])), pct(now.get(name, []))))
    lines += ["", "## Survivors", "", "| file:line | operator | original | mutated |", "|---|---|---|---|"]
    for r in sorted((r for r in rows if r["status"] == "survived"), key=lambda r: (r["file"], r["line"])):
        lines.append("| %s:%d | %s | `%s` | `%s` |" % (r["file"], r["line"], r["op"], r["original"].strip().replace("|", "\\|"),
                                                       r["mutated"].strip().replace("|", "\\|")))
    gone = sorted((r for r in results.values() if r["status"] == "gone"), key=lambda r: (r["file"], r["line"]))
    if gone:
        lines += ["", "## Gone since (the line changed or was removed; not counted now)", "",
                  "| file:line | operator | original | its last result |", "|---|---|---|---|"]
        last = {r["id"]: r["status"] for r in first_results.values()}
        for r in gone:
            lines.append("| %s:%d | %s | `%s` | %s |" % (r["file"], r["line"], r["op"],
                                                        r["original"].strip().replace("|", "\\|"), last.get(r["id"], "-")))
    lines += ["", "## Equivalent (judged by hand)", "", "| file:line | operator | mutated | why equivalent |",
              "|---|---|---|---|"]
    for r in sorted((r for r in rows if r["status"] == "equivalent"), key=lambda r: (r["file"], r["line"])):
        lines.append("| %s:%d | %s | `%s` | %s |" % (r["file"], r["line"], r["op"], r["mutated"].strip().replace("|", "\\|"),
                                                     equivalent[r["id"]]))
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    return counts
