#include "glocal_planner/enhanced_search.h"

#include <algorithm>
#include <limits>
#include <numeric>
#include <tuple>

namespace glocal_planner {

namespace {
constexpr double kEps = 1e-9;
}  // namespace

using glocal::Route;

EnhancedSearch::EnhancedSearch(const glocal::PlanningProblem& p, glocal::Rng& rng)
    : p_(p), table_(p), groups_(glocal::precedenceGroups(p, "(planning problem)")), rng_(rng) {
  n_ = static_cast<int>(p.tasks.size());
  m_ = static_cast<int>(p.agents.size());
  capable_.resize(groups_.size());
  for (std::size_t g = 0; g < groups_.size(); ++g) {
    for (int a = 0; a < m_; ++a) {
      if (groups_.canTake(p, a, static_cast<int>(g))) capable_[g].push_back(a);
    }
  }
  relatives_.resize(n_);
  for (int t = 0; t < n_; ++t) {
    relatives_[t] = groups_.ancestors[t];
    relatives_[t].insert(relatives_[t].end(), groups_.descendants[t].begin(), groups_.descendants[t].end());
  }
  // Nearest tasks of every task, for "related" removals.
  near_.resize(n_);
  for (int t = 0; t < n_; ++t) {
    near_[t].resize(n_);
    std::iota(near_[t].begin(), near_[t].end(), 0);
    std::sort(near_[t].begin(), near_[t].end(), [&](int a, int b) { return table_.time(t, a) < table_.time(t, b); });
  }
  in_segment_.assign(n_, 0);
  removed_mark_.assign(n_, 0);
}

void EnhancedSearch::refresh(State& s) const {
  s.makespan = 0;
  s.total = 0;
  for (int a = 0; a < m_; ++a) {
    s.times[a] = routeTime(a, s.routes[a]);
    s.makespan = std::max(s.makespan, s.times[a]);
    s.total += s.times[a];
  }
  s.objective = glocal::objectiveOf(p_, s.makespan, s.total);
}

bool EnhancedSearch::better(const State& a, const State& b) {
  return a.objective < b.objective - kEps || (a.objective <= b.objective + kEps && a.total < b.total - kEps);
}

// Time added by putting task t before position k of agent a's route r.
double EnhancedSearch::addedTime(int a, const Route& r, std::size_t k, int t) const {
  const int before = k == 0 ? table_.startNode(a) : r[k - 1];
  double add = table_.time(a, before, t) + p_.tasks[t].duration_s;
  if (k < r.size()) return add + table_.time(a, t, r[k]) - table_.time(a, before, r[k]);
  return add + table_.endTime(a, t) - table_.endTime(a, before);
}

// The cheapest place for t in r that keeps its pairs with the tasks already in r: after every
// predecessor, before every successor. Returns (added time, position).
std::pair<double, std::size_t> EnhancedSearch::cheapestSlot(int a, const Route& r, int t) const {
  std::size_t lo = 0, hi = r.size();
  if (!relatives_[t].empty()) {
    for (std::size_t i = 0; i < r.size(); ++i) {
      for (int x : groups_.ancestors[t]) {
        if (r[i] == x) lo = std::max(lo, i + 1);
      }
      for (int x : groups_.descendants[t]) {
        if (r[i] == x) hi = std::min(hi, i);
      }
    }
  }
  double best = std::numeric_limits<double>::infinity();
  std::size_t where = lo;
  for (std::size_t k = lo; k <= hi; ++k) {
    const double add = addedTime(a, r, k, t);
    if (add < best) {
      best = add;
      where = k;
    }
  }
  return {best, where};
}

// Inserts group g where the objective grows least (then the added time is least) among the
// agents that can take it: its tasks in order, each at its cheapest slot on that agent.
void EnhancedSearch::insertBest(State& s, int g) {
  const auto& members = groups_.members[g];
  double best_objective = std::numeric_limits<double>::infinity(), best_add = best_objective;
  int best_a = -1;
  std::size_t best_k = 0;
  for (int a : capable_[g]) {
    double add = 0;
    std::size_t k = 0;
    if (members.size() == 1) {
      std::tie(add, k) = cheapestSlot(a, s.routes[a], members.front());
    } else {
      scratch_ = s.routes[a];
      for (int t : members) {
        const auto slot = cheapestSlot(a, scratch_, t);
        scratch_.insert(scratch_.begin() + static_cast<long>(slot.second), t);
      }
      add = routeTime(a, scratch_) - s.times[a];
    }
    double others = 0;  // makespan of the other routes
    for (int b = 0; b < m_; ++b) {
      if (b != a) others = std::max(others, s.times[b]);
    }
    const double objective = glocal::objectiveOf(p_, std::max(others, s.times[a] + add), s.total + add);
    if (objective < best_objective - kEps || (objective <= best_objective + kEps && add < best_add)) {
      best_objective = objective;
      best_add = add;
      best_a = a;
      best_k = k;
    }
  }
  Route& r = s.routes[best_a];
  if (members.size() == 1) {
    r.insert(r.begin() + static_cast<long>(best_k), members.front());
  } else {
    for (int t : members) {
      const auto slot = cheapestSlot(best_a, r, t);
      r.insert(r.begin() + static_cast<long>(slot.second), t);
    }
  }
  s.times[best_a] += best_add;
  s.total += best_add;
}

// 2-opt on one route (durations do not depend on the order, only travel does). A stretch that
// holds two linked tasks is never reversed: that would swap their order.
void EnhancedSearch::twoOpt(int a, Route& r) {
  bool improved = true;
  const int len = static_cast<int>(r.size());
  auto node = [&](int i) { return i < 0 ? table_.startNode(a) : r[i]; };
  while (improved) {
    improved = false;
    for (int i = -1; i < len - 1; ++i) {
      // r[i+1 .. j-1] is the stretch; grow it one task at a time, marking what it holds.
      for (int j = i + 2; j <= len; ++j) {
        const int added = r[j - 1];
        bool linked = false;
        for (int x : relatives_[added]) linked = linked || in_segment_[x];
        if (linked) break;  // every longer stretch holds the pair too
        in_segment_[added] = 1;
        const int x1 = node(i), x2 = r[i + 1], y1 = r[j - 1];
        double before = table_.time(a, x1, x2), after = table_.time(a, x1, y1);
        if (j < len) {
          before += table_.time(a, y1, r[j]);
          after += table_.time(a, x2, r[j]);
        } else {
          before += table_.endTime(a, y1);
          after += table_.endTime(a, x2);
        }
        if (after < before - kEps) {
          std::reverse(r.begin() + i + 1, r.begin() + j);
          improved = true;
          for (int k = i + 1; k < j; ++k) in_segment_[r[k]] = 0;
          break;
        }
      }
      for (int k = i + 1; k < len; ++k) in_segment_[r[k]] = 0;
    }
  }
}

EnhancedSearch::State EnhancedSearch::initial() {
  State s;
  s.routes.assign(m_, {});
  s.times.assign(m_, 0);
  refresh(s);
  std::vector<int> order(groups_.size());
  std::iota(order.begin(), order.end(), 0);
  for (int i = static_cast<int>(order.size()) - 1; i > 0; --i) std::swap(order[i], order[rng_.below(static_cast<std::uint32_t>(i + 1))]);
  for (int g : order) insertBest(s, g);
  for (int a = 0; a < m_; ++a) twoOpt(a, s.routes[a]);
  refresh(s);
  return s;
}

// Ruin (random or related tasks, biased to the longest route; whole groups) and recreate.
void EnhancedSearch::move(State& s) {
  const int q = std::min(n_, 2 + static_cast<int>(rng_.below(static_cast<std::uint32_t>(std::max(2, n_ / 8)))));
  removed_groups_.clear();
  int removed_tasks = 0;
  auto take = [&](int t) {
    const int g = groups_.group_of[t];
    if (removed_mark_[groups_.members[g].front()]) return;
    for (int u : groups_.members[g]) removed_mark_[u] = 1;
    removed_groups_.push_back(g);
    removed_tasks += static_cast<int>(groups_.members[g].size());
  };
  if (rng_.chance(0.5)) {
    // Related: a task of the longest route and its nearest neighbours.
    int longest = 0;
    for (int a = 1; a < m_; ++a) {
      if (s.times[a] > s.times[longest]) longest = a;
    }
    const Route& r = s.routes[longest];
    const int seed = r.empty() ? static_cast<int>(rng_.below(n_)) : r[rng_.below(static_cast<std::uint32_t>(r.size()))];
    for (int t : near_[seed]) {
      if (removed_tasks >= q) break;
      if (rng_.chance(0.8)) take(t);
    }
  } else {
    while (removed_tasks < q) take(static_cast<int>(rng_.below(n_)));
  }
  touched_.assign(m_, 0);
  for (int a = 0; a < m_; ++a) {
    Route& r = s.routes[a];
    const std::size_t before = r.size();
    r.erase(std::remove_if(r.begin(), r.end(), [&](int t) { return removed_mark_[t] != 0; }), r.end());
    touched_[a] = r.size() != before;
  }
  refresh(s);
  for (int i = static_cast<int>(removed_groups_.size()) - 1; i > 0; --i) {
    std::swap(removed_groups_[i], removed_groups_[rng_.below(static_cast<std::uint32_t>(i + 1))]);
  }
  for (int g : removed_groups_) {
    insertBest(s, g);
    for (int u : groups_.members[g]) removed_mark_[u] = 0;
  }
  for (int a = 0; a < m_; ++a) {
    // Re-optimise the routes that changed: lost tasks, or gained some (their time changed).
    const double was = s.times[a];
    s.times[a] = routeTime(a, s.routes[a]);
    if (touched_[a] || s.times[a] != was) twoOpt(a, s.routes[a]);
  }
  refresh(s);
}

}  // namespace glocal_planner
