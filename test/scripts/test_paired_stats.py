#!/usr/bin/python3
"""scripts/paired_stats.py on cases worked out by hand: Holm's adjustment, Cliff's delta, the
exact signed-rank p-values of five pairs, the rank-sum p by the normal approximation, and the
paired bootstrap's properties (fixed seed, degenerate samples)."""
import math
import os
import sys
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
import paired_stats as ps  # noqa: E402


class Holm(unittest.TestCase):
    def test_step_down_with_the_running_maximum(self):
        # Sorted: 0.005 x 4 = 0.02, 0.01 x 3 = 0.03, 0.03 x 2 = 0.06, 0.04 x 1 = 0.04 -> max 0.06.
        adjusted = ps.holm([0.01, 0.04, 0.03, 0.005])
        for got, want in zip(adjusted, [0.03, 0.06, 0.06, 0.02]):
            self.assertAlmostEqual(got, want, places=12)

    def test_missing_p_values_stay_missing_and_the_family_is_the_rest(self):
        # Two p-values: 0.5 x 2 = 1.0 (capped), 0.6 x 1 -> the running maximum 1.0.
        self.assertEqual(ps.holm([None, 0.5, 0.6]), [None, 1.0, 1.0])
        self.assertEqual(ps.holm([0.2]), [0.2])


class CliffsDelta(unittest.TestCase):
    def test_pairs_counted_by_hand(self):
        # 1 < 2, 2, 4 (-3); 2 = 2, 2 = 2, 2 < 4 (-1); 3 > 2, 2, 3 < 4 (+1): -3 of 9.
        self.assertAlmostEqual(ps.cliffs_delta([1, 2, 3], [2, 2, 4]), -1 / 3, places=12)
        self.assertEqual(ps.cliffs_delta([5, 6], [1, 2, 3]), 1.0)
        self.assertEqual(ps.cliffs_delta([1, 2], [1, 2]), 0.0)
        with self.assertRaises(ValueError):
            ps.cliffs_delta([], [1])


class SignedRank(unittest.TestCase):
    def test_exact_p_of_five_pairs(self):
        # Differences 1..5, all positive: W- = 0, one of the 2^5 sign patterns each way: 2/32.
        self.assertAlmostEqual(ps.signed_rank_p([11, 12, 13, 14, 15], [10] * 5), 2 / 32, places=12)
        # Differences 1, 2, -3, 4, 5: W- = 3; subsets of {1..5} summing to <= 3 are {}, {1}, {2},
        # {3}, {1, 2}: 5 of 32 each way, 10/32.
        self.assertAlmostEqual(ps.signed_rank_p([11, 12, 7, 14, 15], [10] * 5), 10 / 32, places=12)

    def test_no_difference_is_no_test(self):
        self.assertIsNone(ps.signed_rank_p([3, 4], [3, 4]))


class Bootstrap(unittest.TestCase):
    def test_a_constant_has_a_point_interval_and_the_seed_fixes_the_rest(self):
        self.assertEqual(ps.bootstrap_ci([5, 5, 5]), (5, 5))
        values = [0, 1, 2, 3, 50, 7, 8, 9, 4, 6]
        self.assertEqual(ps.bootstrap_ci(values), ps.bootstrap_ci(values))
        lo, hi = ps.bootstrap_ci(values)
        self.assertLessEqual(lo, 4.5)  # the sample median
        self.assertGreaterEqual(hi, 4.5)
        self.assertLess(hi - lo, 9)  # far narrower than the range: the outlier does not drive a median
        with self.assertRaises(ValueError):
            ps.bootstrap_ci([])


class Compare(unittest.TestCase):
    def test_every_figure_of_one_comparison(self):
        x, y = [11, 12, 13, 14, 15], [10] * 5
        c = ps.compare(x, y)
        self.assertEqual(c["n"], 5)
        self.assertAlmostEqual(c["signed_rank_p"], 2 / 32, places=12)
        self.assertEqual(c["cliffs_delta"], 1.0)
        self.assertEqual(c["median_difference"], 3)
        lo, hi = c["median_difference_ci"]
        self.assertTrue(1 <= lo <= 3 <= hi <= 5, c)
        # Rank sum by hand: y's five 10s take ranks 1-5, x ranks 6-10, W = 40; mean 27.5,
        # sd sqrt(5 * 5 * 11 / 12); two-sided normal p.
        z = (40 - 27.5) / math.sqrt(25 * 11 / 12)
        self.assertAlmostEqual(c["rank_sum_p"], 2 * (1 - 0.5 * (1 + math.erf(z / math.sqrt(2)))), places=12)
        with self.assertRaises(ValueError):
            ps.compare([1, 2], [1])

    def test_runs_are_paired_by_seed(self):
        xs = [dict(seed=s, makespan=100 + s) for s in (3, 1, 2)]
        ys = [dict(seed=s, makespan=200 + s) for s in (4, 2, 3)]
        self.assertEqual(ps.pair_by_seed(xs, ys), ([102, 103], [202, 203]))


if __name__ == "__main__":
    unittest.main(verbosity=2)
