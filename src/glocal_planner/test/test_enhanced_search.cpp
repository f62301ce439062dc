// Enhanced mode's route improvement (enhanced_two_opt.cpp) against a brute-force oracle: after
// the start, every route admits no improving 2-opt move between two edges whose four ends are
// tasks (moves reversing a stretch that holds a linked pair are not allowed). The neighbour-list
// search with don't-look bits must find every such move: each has an end whose new edge is
// shorter than the edge it loses there, and the start looks from every task.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "glocal_core/precedence.h"
#include "glocal_core/rng.h"
#include "glocal_core/travel_table.h"
#include "glocal_planner/enhanced_search.h"
#include "test_helpers.h"

using namespace glocal_planner;

namespace {

// Whether r[lo .. hi] holds a task and one of its linked tasks.
bool holdsPair(const glocal::PrecedenceGroups& g, const glocal::Route& r, std::size_t lo, std::size_t hi) {
  for (std::size_t u = lo; u <= hi; ++u) {
    for (std::size_t v = lo; v <= hi; ++v) {
      for (int x : g.descendants[r[u]]) {
        if (x == r[v]) return true;
      }
    }
  }
  return false;
}

// The largest saving of a 2-opt move on route r of agent a that replaces edges (r[i], r[i+1])
// and (r[j], r[j+1]) by (r[i], r[j]) and (r[i+1], r[j+1]), i < j, reversing r[i+1 .. j].
double bestTaskOnlyTwoOpt(const glocal::PlanningProblem& p, const glocal::TravelTable& table, int a, const glocal::Route& r) {
  const auto groups = glocal::precedenceGroups(p, "(test)");
  double best = 0;
  for (std::size_t i = 0; i + 1 < r.size(); ++i) {
    for (std::size_t j = i + 1; j + 1 < r.size(); ++j) {
      if (holdsPair(groups, r, i + 1, j)) continue;
      const double saving = table.time(a, r[i], r[i + 1]) + table.time(a, r[j], r[j + 1]) - table.time(a, r[i], r[j]) -
                            table.time(a, r[i + 1], r[j + 1]);
      best = std::max(best, saving);
    }
  }
  return best;
}

}  // namespace

TEST(EnhancedSearch, StartRoutesAreTwoOptOptimal) {
  int routes_checked = 0;
  for (std::uint64_t seed = 1; seed <= 120; ++seed) {
    glocal::Rng draw(seed);
    const int agents = 1 + static_cast<int>(draw.below(4));
    const int tasks = 20 + static_cast<int>(draw.below(60));
    auto p = glocal_test::randomProblem(seed, agents, tasks, 1 + static_cast<int>(draw.below(2)), draw.chance(0.5));
    if (seed % 3 == 0) glocal_test::addRandomPrecedence(p, seed, false);
    if (seed % 4 == 0) glocal_test::addRandomExtensions(p, seed, true);
    glocal::Rng rng(seed);
    EnhancedSearch search(p, rng);
    const glocal::TravelTable table(p);
    const EnhancedSearch::State s = search.initial();
    for (int a = 0; a < agents; ++a) {
      const glocal::Route& r = s.routes[a];
      EXPECT_LE(bestTaskOnlyTwoOpt(p, table, a, r), 1e-9 * (1 + s.times[a])) << "seed " << seed << " agent " << a;
      routes_checked += r.size() >= 4;
    }
  }
  EXPECT_GT(routes_checked, 150);
}
