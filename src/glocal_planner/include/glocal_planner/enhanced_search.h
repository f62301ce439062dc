#pragma once
// The moves of mode enhanced (enhanced_planner.h), on their own so that tests can check every
// state they produce. Tasks linked by precedence (docs/design.md §14) move as one group: a ruin
// removes whole groups, the recreate step inserts a group's tasks onto one agent (one that can do
// all of them, and its pin) in an order that keeps every pair, and 2-opt never reverses a stretch
// holding two linked tasks. Every state therefore keeps every pair, pin and capability.
#include <utility>
#include <vector>

#include "glocal_core/planning_problem.h"
#include "glocal_core/precedence.h"
#include "glocal_core/rng.h"
#include "glocal_core/routes.h"
#include "glocal_core/travel_table.h"

namespace glocal_planner {

class EnhancedSearch {
 public:
  EnhancedSearch(const glocal::PlanningProblem& p, glocal::Rng& rng);

  struct State {
    std::vector<glocal::Route> routes;  // one per planning agent
    std::vector<double> times;          // route time per planning agent [s]
    double makespan = 0;
    double total = 0;                   // sum of the route times [s]
    double objective = 0;
  };

  // Greedy insertion of every group (random order) where the objective grows least, then 2-opt.
  State initial();
  // One ruin-and-recreate step on `s` (random or related tasks, biased to the longest route).
  void move(State& s);
  // Better objective, ties to the smaller total.
  static bool better(const State& a, const State& b);
  // Route times, makespan, total and objective from the routes.
  void refresh(State& s) const;

 private:
  double routeTime(int a, const glocal::Route& r) const { return glocal::routeTime(p_, table_, a, r); }
  // Time added by putting task t before position k of agent a's route r.
  double addedTime(int a, const glocal::Route& r, std::size_t k, int t) const;
  // The cheapest place for t in r that keeps its pairs with the tasks already in r: after every
  // predecessor, before every successor. Returns (added time, position).
  std::pair<double, std::size_t> cheapestSlot(int a, const glocal::Route& r, int t) const;
  void insertBest(State& s, int g);
  void twoOpt(int a, glocal::Route& r);

  const glocal::PlanningProblem& p_;
  glocal::TravelTable table_;
  glocal::PrecedenceGroups groups_;
  glocal::Rng& rng_;
  int n_ = 0, m_ = 0;
  std::vector<std::vector<int>> capable_;    // per group: agents that can take it
  std::vector<std::vector<int>> relatives_;  // per task: its linked tasks (before or after it)
  std::vector<std::vector<int>> near_;       // per task: every task, nearest first
  std::vector<int> removed_groups_;
  std::vector<char> removed_mark_, in_segment_, touched_;
  glocal::Route scratch_;
};

}  // namespace glocal_planner
