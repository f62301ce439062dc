#!/usr/bin/python3
"""The statistics of a comparison of two approaches over the same seeds (docs/research.md):
runs with the same seed are paired, so the test is Wilcoxon's signed-rank test on the paired
differences (the paper's rank-sum test is kept beside it for comparison); the p-values of one
table are corrected together (Holm); each comparison has effect sizes — Cliff's delta and the
median paired difference, with a bootstrap 95 % interval. SciPy's tests; what SciPy (1.10, Debian
12) lacks — Holm, Cliff's delta, the paired bootstrap — is written here.

    from paired_stats import compare
    c = compare(planner_makespans, glocal_makespans)   # equal length, same seed at each index
"""
import random
import statistics

from scipy.stats import ranksums, wilcoxon

BOOTSTRAP_RESAMPLES = 10000
BOOTSTRAP_SEED = 1  # fixed: a report regenerated from its CSV gives the same intervals


def holm(pvalues):
    """Holm's step-down adjustment of a family of p-values (None entries are left out and stay
    None), in the input order: the k-th smallest of m is multiplied by m - k + 1, the running
    maximum taken, capped at 1."""
    indexed = sorted((p, i) for i, p in enumerate(pvalues) if p is not None)
    m = len(indexed)
    adjusted = list(pvalues)
    running = 0.0
    for k, (p, i) in enumerate(indexed):
        running = max(running, min(1.0, (m - k) * p))
        adjusted[i] = running
    return adjusted


def cliffs_delta(x, y):
    """P(X > Y) - P(X < Y) over all pairs of one value of x and one of y, in [-1, 1]."""
    if not x or not y:
        raise ValueError("Cliff's delta needs two non-empty samples")
    greater = sum(1 for a in x for b in y if a > b)
    less = sum(1 for a in x for b in y if a < b)
    return (greater - less) / (len(x) * len(y))


def signed_rank_p(x, y):
    """Two-sided Wilcoxon signed-rank p-value of the paired differences x - y; None when every
    difference is zero (no evidence either way, and SciPy refuses it)."""
    d = [a - b for a, b in zip(x, y)]
    if not any(d):
        return None
    # Exact for small samples without zero differences; with zeros (equal makespans, common at
    # one failure) SciPy's exact distribution does not apply: the normal approximation, said so.
    return float(wilcoxon(x, y, method="approx" if 0 in d else "auto").pvalue)


def bootstrap_ci(values, statistic=statistics.median, resamples=BOOTSTRAP_RESAMPLES, level=0.95, seed=BOOTSTRAP_SEED):
    """Percentile bootstrap interval of `statistic` over `values` (resampled with replacement)."""
    if not values:
        raise ValueError("a bootstrap needs values")
    rng = random.Random(seed)
    n = len(values)
    stats = sorted(statistic([values[rng.randrange(n)] for _ in range(n)]) for _ in range(resamples))
    lo = stats[int((1 - level) / 2 * resamples)]
    hi = stats[min(resamples - 1, int((1 + level) / 2 * resamples))]
    return lo, hi


def compare(x, y):
    """x and y paired by index (the same seed). Returns the signed-rank p, the rank-sum p, Cliff's
    delta of x against y, and the median of x - y with its bootstrap 95 % interval."""
    if len(x) != len(y) or not x:
        raise ValueError("paired samples must be non-empty and of equal length (%d, %d)" % (len(x), len(y)))
    d = [a - b for a, b in zip(x, y)]
    return dict(n=len(x), signed_rank_p=signed_rank_p(x, y), rank_sum_p=float(ranksums(x, y).pvalue),
                cliffs_delta=cliffs_delta(x, y), median_difference=statistics.median(d),
                median_difference_ci=bootstrap_ci(d))


def pair_by_seed(rows_x, rows_y, key="seed", value="makespan"):
    """The values of the runs both sides have, paired by `key`, in key order."""
    by_x = {r[key]: r[value] for r in rows_x}
    by_y = {r[key]: r[value] for r in rows_y}
    common = sorted(set(by_x) & set(by_y))
    return [by_x[k] for k in common], [by_y[k] for k in common]


if __name__ == "__main__":
    import sys

    if sys.argv[1:] in (["-h"], ["--help"]):
        print(__doc__.strip())
        sys.exit(0)
    sys.exit("usage: paired_stats.py is a module (scripts/analyze.py uses it); --help says what it computes")
