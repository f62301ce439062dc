"""Which mutants a bounded check runs (docs/testing.md, "The bounded mutation check"):

1. every mutant one of whose files changed since the commit of the last full check: the files it
   edits, its own manifest file, and the files of the tests it names (test_files, and what the
   ctest entries run);
2. then a sample of the rest in an order drawn from the commit being checked (a hash of the commit
   and the mutant's name: the same commit always checks the same sample, the next one another),
   taken while the seconds each took in the last full check still fit the budget.
"""
import fnmatch
import hashlib
import re
import subprocess

DEFAULT_SECONDS = 45.0  # the estimate for a mutant the last full check did not time


def git(root, *args):
    r = subprocess.run(["git"] + list(args), cwd=root, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if r.returncode != 0:
        raise RuntimeError("git %s: %s" % (" ".join(args), r.stderr.strip()))
    return r.stdout


def changed_files(root, since):
    """Files changed from commit `since` to the working tree (committed, staged, unstaged, and
    untracked files git does not ignore)."""
    files = set(git(root, "diff", "--name-only", since).split())
    files |= set(git(root, "ls-files", "--others", "--exclude-standard").split())
    return files


def ctest_names_matching(regexes, names):
    """The ctest names a mutant's tests select, as `ctest -R` would (a regex search)."""
    pattern = re.compile("|".join(regexes))
    return [n for n in names if pattern.search(n)]


def files_of(mutant, tests_files):
    """Every file whose change puts the mutant in the bounded check. `tests_files` maps a ctest name
    to the set of files it runs (folders end in '/')."""
    files = {e["file"] for e in mutant["edits"]} | set(mutant["test_files"])
    files.add(mutant["manifest"])
    for name in ctest_names_matching(mutant["tests"], tests_files):
        files |= tests_files[name]
    return files


def touches(files, changed):
    for f in files:
        if f.endswith("/"):
            if any(c.startswith(f) for c in changed):
                return True
        elif any(c == f or fnmatch.fnmatch(c, f) for c in changed):
            return True
    return False


def sample_order(mutants, commit):
    return sorted(mutants, key=lambda m: hashlib.sha256((commit + ":" + m["name"]).encode()).hexdigest())


def estimate(mutants, seconds):
    """Seconds the mutants took in the last full check (DEFAULT_SECONDS for one it did not time)."""
    return sum(seconds.get(m["name"], DEFAULT_SECONDS) for m in mutants)


def select(mutants, changed, tests_files, commit, seconds, budget_s):
    """Returns (changed_mutants, sampled_mutants). `seconds` maps a mutant's name to what it took in
    the last full check; the sample takes mutants in the commit's order while their estimates fit
    in what the changed mutants leave of `budget_s` (a mutant that does not fit is passed over and
    the next tried, so the budget fills)."""
    picked = [m for m in mutants if touches(files_of(m, tests_files), changed)]
    left = budget_s - estimate(picked, seconds)
    sample = []
    for m in sample_order([m for m in mutants if m not in picked], commit):
        cost = estimate([m], seconds)
        if cost <= left:
            sample.append(m)
            left -= cost
    return picked, sample
