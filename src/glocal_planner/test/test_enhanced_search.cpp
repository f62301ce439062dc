// Enhanced mode's route improvement (enhanced_two_opt.cpp) against a brute-force oracle: after
// the start, no route admits an improving 2-opt move, the route's start and end included (a
// move reversing a stretch that holds a linked pair is not allowed). The neighbour-list search
// with don't-look bits must find every such move: one between four tasks has an end whose new
// edge is shorter than the edge it loses there, one at the start or end is tried from every task.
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

// The largest saving of a 2-opt move on route r of agent a: edges (node(i), r[i+1]) and
// (r[j], node(j+1)) replaced by (node(i), r[j]) and (r[i+1], node(j+1)), reversing r[i+1 .. j],
// for -1 <= i < j < |r|, where node(-1) is the agent's start and node(|r|) the route's end
// (TravelTable::endTime: home, the nearest depot, or nothing).
double bestTwoOpt(const glocal::PlanningProblem& p, const glocal::TravelTable& table, int a, const glocal::Route& r) {
  const auto groups = glocal::precedenceGroups(p, "(test)");
  const int len = static_cast<int>(r.size());
  // Travel from node u (a task, or -1: the start) to v (a task, or len: the end).
  const auto leg = [&](int u_index, int v_index) {
    const int u = u_index < 0 ? table.startNode(a) : r[u_index];
    return v_index >= len ? table.endTime(a, u) : table.time(a, u, r[v_index]);
  };
  // The same legs once r[i+1 .. j] is reversed: node(i) -> r[j] and r[i+1] -> node(j+1).
  double best = 0;
  for (int i = -1; i < len; ++i) {
    for (int j = i + 2; j < len; ++j) {
      if (holdsPair(groups, r, i + 1, j)) continue;
      const int u = i < 0 ? table.startNode(a) : r[i];
      const double after =
          table.time(a, u, r[j]) + (j + 1 >= len ? table.endTime(a, r[i + 1]) : table.time(a, r[i + 1], r[j + 1]));
      best = std::max(best, leg(i, i + 1) + leg(j, j + 1) - after);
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
      EXPECT_LE(bestTwoOpt(p, table, a, r), 1e-9 * (1 + s.times[a])) << "seed " << seed << " agent " << a;
      routes_checked += r.size() >= 4;
    }
  }
  EXPECT_GT(routes_checked, 150);
}
