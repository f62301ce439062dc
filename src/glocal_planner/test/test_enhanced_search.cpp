// Enhanced mode's route improvement (enhanced_two_opt.cpp) against a brute-force oracle: after
// the start, no route admits an improving 2-opt move, the route's start and end included (a
// move reversing a stretch that holds a linked pair is not allowed). The neighbour-list search
// with don't-look bits must find every such move: one between four tasks has an end whose new
// edge is shorter than the edge it loses there, one at the start or end is tried from every task.
// And the inter-route exchanges (enhanced_tail_exchange.cpp): two hand-worked cases on a line,
// and a brute-force oracle that builds and scores every exchange of the neighbourhood.
#include <gtest/gtest.h>

#include <algorithm>
#include <utility>
#include <vector>

#include "glocal_core/mission.h"
#include "glocal_core/precedence.h"
#include "glocal_core/rng.h"
#include "glocal_core/routes.h"
#include "glocal_core/travel_table.h"
#include "glocal_planner/enhanced_search.h"
#include "test_helpers.h"

using namespace glocal_planner;

namespace {

// Agents in [agents, agents + agent_span), tasks in [tasks, tasks + task_span).
struct Sizes {
  int agents, agent_span, tasks, task_span;
};

// A random problem drawn with `draw`: 1-2 capabilities, closed tours or not, agents mid-mission
// when `mid_mission`; precedence every third seed (pinned groups when `pins`), depots, weights and
// speeds every fourth.
glocal::PlanningProblem drawProblem(std::uint64_t seed, glocal::Rng& draw, Sizes sizes, bool mid_mission, bool pins) {
  const int agents = sizes.agents + static_cast<int>(draw.below(static_cast<std::uint32_t>(sizes.agent_span)));
  const int tasks = sizes.tasks + static_cast<int>(draw.below(static_cast<std::uint32_t>(sizes.task_span)));
  const int capabilities = 1 + static_cast<int>(draw.below(2));
  auto p = glocal_test::randomProblem(seed, agents, tasks, capabilities, draw.chance(0.5), mid_mission);
  if (seed % 3 == 0) glocal_test::addRandomPrecedence(p, seed, pins);
  if (seed % 4 == 0) glocal_test::addRandomExtensions(p, seed, true);
  return p;
}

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
    const auto p = drawProblem(seed, draw, {1, 4, 20, 60}, false, false);
    const int agents = static_cast<int>(p.agents.size());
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

namespace {

// Whether agent c may take task t in a tail exchange: no pairs, its capability, no other pin.
bool mayTake(const glocal::PlanningProblem& p, int c, int t) {
  if (!p.tasks[t].before.empty() || (p.tasks[t].pinned_agent >= 0 && p.tasks[t].pinned_agent != c)) return false;
  for (const auto& task : p.tasks) {
    if (std::find(task.before.begin(), task.before.end(), t) != task.before.end()) return false;
  }
  return glocal::canDo(p.agents[c].capabilities, p.tasks[t].capability);
}

// The best (objective, then total) of every tail exchange from the longest route (the first of
// the longest) a, priced from scratch by building the two routes and scoring the plan: with every
// other route b, a = a[0 .. ia] + b[ib+1 ..] and b = b[0 .. ib] + a[ia+1 ..], or
// a = a[0 .. ia] + reversed b[0 .. ib] and b = reversed a[ia+1 ..] + b[ib+1 ..], for
// -1 <= ia < |a| and -1 <= ib < |b|, moving only tasks their new agent may take.
glocal::RouteScore bestExchange(const glocal::PlanningProblem& p, const glocal::TravelTable& table,
                                const std::vector<glocal::Route>& routes) {
  const glocal::RouteScore now = glocal::score(p, table, routes);
  glocal::RouteScore best = now;
  int a = 0;
  for (int k = 0; k < static_cast<int>(routes.size()); ++k) {
    if (glocal::routeTime(p, table, k, routes[k]) > glocal::routeTime(p, table, a, routes[a])) a = k;
  }
  const glocal::Route& ra = routes[a];
  for (int b = 0; b < static_cast<int>(routes.size()); ++b) {
    const glocal::Route& rb = routes[b];
    if (b == a) continue;
    for (int ia = -1; ia < static_cast<int>(ra.size()); ++ia) {
      for (int ib = -1; ib < static_cast<int>(rb.size()); ++ib) {
        for (bool reversed : {false, true}) {
          glocal::Route head_a(ra.begin(), ra.begin() + (ia + 1)), tail_a(ra.begin() + (ia + 1), ra.end());
          glocal::Route head_b(rb.begin(), rb.begin() + (ib + 1)), tail_b(rb.begin() + (ib + 1), rb.end());
          std::vector<glocal::Route> next = routes;
          glocal::Route& na = next[a];
          glocal::Route& nb = next[b];
          if (reversed) {
            std::reverse(head_b.begin(), head_b.end());
            std::reverse(tail_a.begin(), tail_a.end());
            na = head_a;
            na.insert(na.end(), head_b.begin(), head_b.end());
            nb = tail_a;
            nb.insert(nb.end(), tail_b.begin(), tail_b.end());
          } else {
            na = head_a;
            na.insert(na.end(), tail_b.begin(), tail_b.end());
            nb = head_b;
            nb.insert(nb.end(), tail_a.begin(), tail_a.end());
          }
          bool allowed = true;
          for (int t : reversed ? head_b : tail_b) allowed = allowed && mayTake(p, a, t);
          for (int t : tail_a) allowed = allowed && mayTake(p, b, t);
          if (!allowed) continue;
          const glocal::RouteScore s = glocal::score(p, table, next);
          if (s.objective < best.objective - 1e-9 ||
              (s.objective <= best.objective + 1e-9 && s.sum_s < best.sum_s - 1e-9)) {
            best = s;
          }
        }
      }
    }
  }
  return best;
}

// Pins two tasks without pairs to an agent that can do them, as a re-plan pins the successor of
// a task in progress: a tail exchange must leave them there.
void pinLoneTasks(glocal::PlanningProblem& p, glocal::Rng& draw) {
  for (int k = 0; k < 2; ++k) {
    const int t = static_cast<int>(draw.below(static_cast<std::uint32_t>(p.tasks.size())));
    const int a = static_cast<int>(draw.below(static_cast<std::uint32_t>(p.agents.size())));
    if (mayTake(p, a, t)) p.tasks[t].pinned_agent = a;
  }
}

// Agents starting (and, on closed tours, ending) at x = agent_xs and capability-0 tasks at
// x = task_xs, all on the x axis, at v_max 1: times are distances.
glocal::PlanningProblem onALine(const std::vector<double>& agent_xs, const std::vector<double>& task_xs,
                                bool closed_tours) {
  glocal::PlanningProblem p;
  p.v_max = 1.0;
  p.return_to_start = closed_tours;
  for (double x : agent_xs) {
    glocal::PlanningAgent agent;
    agent.capabilities = 1;
    agent.start = {x, 0.0};
    agent.home = agent.start;
    p.agents.push_back(agent);
  }
  for (double x : task_xs) {
    glocal::PlanningTask task;
    task.capability = 0;
    task.position = {x, 0.0};
    p.tasks.push_back(task);
  }
  return p;
}

// A state holding `routes`, its times computed by `search`.
EnhancedSearch::State stateOf(const EnhancedSearch& search, std::vector<glocal::Route> routes) {
  EnhancedSearch::State s;
  s.times.assign(routes.size(), 0.0);
  s.routes = std::move(routes);
  search.refresh(s);
  return s;
}

}  // namespace

// Two agents at the origin on closed tours (v_max 1: times are distances), tasks at x = 10, -10
// (agent 0) and x = -11, 11 (agent 1): 40 and 44. Exchanging the tails joins 10 to 11 and -11
// to -10: both routes 22, the optimum (twice the farthest task).
TEST(EnhancedSearch, ExchangingTailsSeparatesTwoCrossedRoutes) {
  glocal::PlanningProblem p = onALine({0.0, 0.0}, {10.0, -10.0, -11.0, 11.0}, true);
  glocal::Rng rng(1);
  EnhancedSearch search(p, rng);
  EnhancedSearch::State s = stateOf(search, {{0, 1}, {2, 3}});
  ASSERT_NEAR(s.makespan, 44.0, 1e-9);
  EXPECT_GE(search.exchangeTails(s), 1);
  EXPECT_NEAR(s.makespan, 22.0, 1e-9);
  EXPECT_NEAR(s.total, 44.0, 1e-9);
  for (auto& r : s.routes) std::sort(r.begin(), r.end());
  EXPECT_EQ(s.routes, (std::vector<glocal::Route>{{0, 3}, {1, 2}}));
  // Task 3 (x = 11) now needs a capability agent 0 lacks: it stays on agent 1.
  p.tasks[3].capability = 1;
  p.agents[1].capabilities = 3;
  EnhancedSearch capable(p, rng);
  s = stateOf(capable, {{0, 1}, {2, 3}});
  capable.exchangeTails(s);
  EXPECT_TRUE(glocal::isFeasible(p, s.routes));
  EXPECT_LE(s.objective, 44.0 + 1e-9);
  EXPECT_NE(std::find(s.routes[1].begin(), s.routes[1].end(), 3), s.routes[1].end());
}

// After exchangeTails no tail exchange improves the plan. With at most 17 tasks each task's 16
// nearest are all the others, so the neighbour lists reach every exchange that gives a task of the
// longest route a new neighbour on another route; the whole-route swaps and the hand-overs to an
// idle agent are tried apart. bestExchange prices them all from scratch.
TEST(EnhancedSearch, NoTailExchangeImprovesAfterExchangeTails) {
  int applied = 0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    glocal::Rng draw(seed);
    auto p = drawProblem(seed, draw, {2, 3, 6, 12}, seed % 5 == 0, seed % 2 == 0);
    if (seed % 2 == 1) pinLoneTasks(p, draw);
    glocal::Rng rng(seed);
    EnhancedSearch search(p, rng);
    const glocal::TravelTable table(p);
    EnhancedSearch::State s = search.initial();
    for (int step = 0; step < 3; ++step) search.move(s);  // not only the greedy start's shape
    const EnhancedSearch::State before = s;
    applied += search.exchangeTails(s);
    ASSERT_TRUE(glocal::isFeasible(p, s.routes)) << "seed " << seed;
    ASSERT_TRUE(glocal::brokenPrecedence(p, s.routes).empty()) << "seed " << seed;  // pins too
    const glocal::RouteScore now = glocal::score(p, table, s.routes);
    ASSERT_NEAR(s.objective, now.objective, 1e-9 * (1 + now.objective)) << "seed " << seed;
    ASSERT_NEAR(s.total, now.sum_s, 1e-9 * (1 + now.sum_s)) << "seed " << seed;
    EXPECT_FALSE(EnhancedSearch::better(before, s)) << "seed " << seed;
    const glocal::RouteScore best = bestExchange(p, table, s.routes);
    EXPECT_GE(best.objective, now.objective - 1e-9) << "seed " << seed;
    if (best.objective <= now.objective + 1e-9) {
      EXPECT_GE(best.sum_s, now.sum_s - 1e-9) << "seed " << seed;
    }
  }
  EXPECT_GT(applied, 50);
}

// Open tours (v_max 1): agent 0 at x = 0 drives 10, 60, 80 (80 s), agent 1 at x = 100 takes 50
// (50 s). Agent 0's tail 60, 80 reversed in front of agent 1's first task gives agent 1 80, 60, 50
// (20 + 20 + 10 = 50 s) and agent 0 10 (10 s): makespan 50, no route can be shorter (both
// agents are 50 from x = 50), total 60, the least at that makespan.
TEST(EnhancedSearch, ExchangingTailsHandsAReversedTailToTheFrontOfAnotherRoute) {
  const glocal::PlanningProblem p = onALine({0.0, 100.0}, {10.0, 60.0, 80.0, 50.0}, false);
  glocal::Rng rng(1);
  EnhancedSearch search(p, rng);
  EnhancedSearch::State s = stateOf(search, {{0, 1, 2}, {3}});
  ASSERT_NEAR(s.makespan, 80.0, 1e-9);
  search.exchangeTails(s);
  EXPECT_NEAR(s.makespan, 50.0, 1e-9);
  EXPECT_NEAR(s.total, 60.0, 1e-9);
  EXPECT_EQ(s.routes, (std::vector<glocal::Route>{{0}, {2, 1, 3}}));
}
