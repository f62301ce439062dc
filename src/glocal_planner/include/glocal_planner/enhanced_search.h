#pragma once
// The moves of mode enhanced (enhanced_planner.h), on their own so that tests can check every
// state they produce. Tasks linked by precedence (docs/design.md §14) move as one group: a ruin
// removes whole groups, the recreate step inserts a group's tasks onto one agent (one that can do
// all of them, and its pin) in an order that keeps every pair, and 2-opt never reverses a stretch
// holding two linked tasks. Every state therefore keeps every pair, pin and capability.
// A move costs what it changes, not the square of a route's length: a task without pairs is
// inserted looking next to its nearest tasks only (and at the routes' ends), and 2-opt looks
// only from the tasks whose edges changed, along neighbour lists (enhanced_two_opt.cpp).
#include <cstddef>
#include <cstdint>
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

  // Greedy insertion of every group (random order) where the objective grows least, then 2-opt
  // until no improving move is left.
  State initial();
  // One ruin-and-recreate step on `s` (random or related tasks, biased to the longest route).
  void move(State& s);
  // Inter-route 2-opt* from the longest route (enhanced_tail_exchange.cpp): a task x of it is
  // joined to one of its nearest tasks y on another route, by exchanging the two routes' tails
  // (or their heads, reversed); or the longest route is swapped whole with another (plain or
  // reversed), or its tail handed to an idle agent. Improving moves (objective, then total) are
  // applied, each followed by 2-opt on both routes, until none is left. The moved tasks have no
  // pairs and suit their new agent. `s` must hold every task, its times those of its routes (as
  // every State of initial(), move() and refresh() does). Returns the number of exchanges applied.
  int exchangeTails(State& s);
  // Better objective, ties to the smaller total.
  static bool better(const State& a, const State& b);
  // Route times, makespan, total and objective from the routes.
  void refresh(State& s) const;

 private:
  double routeTime(int a, const glocal::Route& r) const { return glocal::routeTime(p_, table_, a, r); }
  // Time added by putting task t before position k of agent a's route r. Defined in the class
  // (implicitly inline), as edge() is: as out-of-line members GCC kept both as calls in the
  // insertion and 2-opt loops (perf showed them as separate functions).
  double addedTime(int a, const glocal::Route& r, std::size_t k, int t) const {
    const int before = k == 0 ? table_.startNode(a) : r[k - 1];
    const double add = table_.time(a, before, t) + p_.tasks[t].duration_s;
    if (k < r.size()) return add + table_.time(a, t, r[k]) - table_.time(a, before, r[k]);
    return add + table_.endTime(a, t) - table_.endTime(a, before);
  }
  // The cheapest place for t in r that keeps its pairs with the tasks already in r: after every
  // predecessor, before every successor. Returns (added time, position).
  std::pair<double, std::size_t> cheapestSlot(int a, const glocal::Route& r, int t) const;
  // The cheapest slot for a task without pairs, looked for next to its nearest tasks (the
  // granular neighbourhood) and at both ends of every route: best added time per agent, in
  // slot_add_ / slot_at_ for the agents of `allowed` (no agent twice: a slot is priced once per
  // call).
  void nearSlots(const State& s, int t, const std::vector<int>& allowed);
  void insertBest(State& s, int g);
  // Positions of the tasks r[from .. to) of agent a's route r (pos_, route_of_).
  void place(int a, const glocal::Route& r, std::size_t from = 0, std::size_t to = SIZE_MAX);
  // Marks t and its route neighbours for the next 2-opt (their edges changed).
  void markAround(const glocal::Route& r, std::size_t k);
  // 2-opt on route a from its marked tasks (don't-look bits): for a marked task x, the moves
  // that give x an edge to one of its nearest tasks shorter than the edge it loses, and the two
  // that give it an edge to the route's start or end; the tasks of a move applied are marked
  // again. Returns the number of moves applied. A pass from every task that applies none leaves
  // no improving 2-opt move. A stretch that holds two linked tasks is never reversed: that would
  // swap their order.
  int twoOpt(int a, glocal::Route& r);
  bool tryTwoOpt(int a, glocal::Route& r, int x, bool forward);
  bool tryEndReversal(int a, glocal::Route& r, int x);
  void requeue(int t);  // marks task t (not a sentinel) and queues it for the running 2-opt
  bool reversible(const glocal::Route& r, int lo, int hi);
  static constexpr double kEps = 1e-9;  // tolerance of every comparison of times and objectives
  static constexpr int kStart = -1;     // the agent's start, before its first task
  static constexpr int kEnd = -2;       // the route's end (home, the nearest depot, or nothing)
  // Edge cost on agent a: u is a task or kStart, v a task or kEnd, either way round (travel is
  // symmetric: the table's times are).
  double edge(int a, int u, int v) const {
    if (u == kEnd || v == kStart) std::swap(u, v);
    const int from = u == kStart ? table_.startNode(a) : u;
    return v == kEnd ? table_.endTime(a, from) : table_.time(a, from, v);
  }
  // Whether agent a may take group g (PrecedenceGroups::canTake, looked up: the insertion asks it
  // for every neighbour it looks at).
  bool canTake(int a, int g) const { return can_take_[static_cast<std::size_t>(g) * m_ + a] != 0; }
  // A stretch r(agent)[lo .. hi] of a route (empty when lo > hi), possibly reversed.
  struct Piece {
    int agent, lo, hi;
    bool reversed;
  };
  bool exchangeOnce(State& s);
  bool exchangeNear(State& s, int a);
  bool exchangeWhole(State& s, int a);
  bool tryExchange(State& s, int a, int ia, int b, int ib, bool reversed);
  // Route time of agent c driving the pieces one after the other, from along_ and work_.
  double piecesTime(const State& s, int c, const Piece& first, const Piece& second) const;
  bool movable(const State& s, const Piece& piece, int c) const;
  void measure(const glocal::Route& r);  // along_, work_ for r's tasks
  // refresh() for the routes marked in `only` (the others' times are kept), or all when null.
  void retime(State& s, const std::vector<char>* only) const;

  const glocal::PlanningProblem& p_;
  glocal::TravelTable table_;
  glocal::PrecedenceGroups groups_;
  glocal::Rng& rng_;
  int n_ = 0, m_ = 0;
  std::vector<std::vector<int>> capable_;    // per group: agents that can take it
  std::vector<char> can_take_;               // per group and agent: groups_.canTake
  std::vector<std::vector<int>> relatives_;  // per task: its linked tasks (before or after it)
  std::vector<std::vector<int>> near_;       // per task: every task, nearest first
  std::vector<int> removed_groups_;
  std::vector<char> removed_mark_, in_segment_, touched_, marked_;
  bool linked_route_ = false;        // the route being 2-opted holds a linked task
  bool has_links_ = false;           // some task of the problem has a pair
  std::vector<int> pos_, route_of_;  // per task: its index in its route, its agent (-1: none)
  std::vector<int> queue_;
  std::vector<double> slot_add_;
  std::vector<double> along_, work_;  // per task: travel at v_max from its route's first task, work up to it
  int top_[3] = {-1, -1, -1};         // the three longest routes, for exchangeOnce
  std::vector<std::size_t> slot_at_;
  // Per slot (named by the task after it, n_ + agent for a route's end): the nearSlots call that
  // last priced it, by its stamp.
  std::vector<unsigned> slot_seen_;
  unsigned slot_stamp_ = 0;
  glocal::Route scratch_;
};

}  // namespace glocal_planner
