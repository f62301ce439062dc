#include "glocal_planner/enhanced_search.h"

#include <algorithm>
#include <limits>
#include <numeric>
#include <tuple>

namespace glocal_planner {

namespace {
// Insertion looks next to this many of a task's nearest tasks (granular neighbourhood), and
// scans whole routes no longer than twice that.
constexpr int kNearSlots = 16;
constexpr std::size_t kWholeRoute = 2 * kNearSlots;
// Chance that a move ends with the tail exchanges of exchangeTails(). At 2 s on the 11 mTSP rows
// above their lower bound (seeds 1-3), the mean gap was 0.01 % at 0.02, 0.02 % at 0.05 and
// 0.09 % at 0.1 (a call looks from every task of the longest route: it costs iterations).
constexpr double kExchangeChance = 0.02;
}  // namespace

using glocal::Route;

EnhancedSearch::EnhancedSearch(const glocal::PlanningProblem& p, glocal::Rng& rng)
    : p_(p), table_(p), groups_(glocal::precedenceGroups(p, "(planning problem)")), rng_(rng) {
  n_ = static_cast<int>(p.tasks.size());
  m_ = static_cast<int>(p.agents.size());
  capable_.resize(groups_.size());
  can_take_.assign(groups_.size() * m_, 0);
  for (std::size_t g = 0; g < groups_.size(); ++g) {
    for (int a = 0; a < m_; ++a) {
      if (!groups_.canTake(p, a, static_cast<int>(g))) continue;
      capable_[g].push_back(a);
      can_take_[g * m_ + a] = 1;
    }
  }
  relatives_.resize(n_);
  for (int t = 0; t < n_; ++t) {
    relatives_[t] = groups_.ancestors[t];
    relatives_[t].insert(relatives_[t].end(), groups_.descendants[t].begin(), groups_.descendants[t].end());
    has_links_ = has_links_ || !relatives_[t].empty();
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
  marked_.assign(n_, 0);
  touched_.assign(m_, 0);
  pos_.assign(n_, 0);
  route_of_.assign(n_, -1);
  slot_add_.assign(m_, 0);
  along_.assign(n_, 0);
  work_.assign(n_, 0);
  slot_at_.assign(m_, 0);
  slot_seen_.assign(n_ + m_, 0);
}

void EnhancedSearch::refresh(State& s) const { retime(s, nullptr); }

void EnhancedSearch::retime(State& s, const std::vector<char>* only) const {
  s.makespan = 0;
  s.total = 0;
  for (int a = 0; a < m_; ++a) {
    if (!only || (*only)[a]) s.times[a] = routeTime(a, s.routes[a]);
    s.makespan = std::max(s.makespan, s.times[a]);
    s.total += s.times[a];
  }
  s.objective = glocal::objectiveOf(p_, s.makespan, s.total);
}

bool EnhancedSearch::better(const State& a, const State& b) {
  return a.objective < b.objective - kEps || (a.objective <= b.objective + kEps && a.total < b.total - kEps);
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

// For a task without pairs: per allowed agent, the cheapest of the slots at both ends of its
// route and next to the task's nearest tasks on it (every slot of a short route).
void EnhancedSearch::nearSlots(const State& s, int t, const std::vector<int>& allowed) {
  if (++slot_stamp_ == 0) {  // wrapped: no slot may look priced already
    std::fill(slot_seen_.begin(), slot_seen_.end(), 0u);
    slot_stamp_ = 1;
  }
  const auto consider = [&](int a, std::size_t k) {
    // A slot is named by the task after it (or the route's end): two neighbours next to each
    // other name the same slot, which is then priced once.
    const Route& r = s.routes[a];
    const int slot = k < r.size() ? r[k] : n_ + a;
    if (slot_seen_[slot] == slot_stamp_) return;
    slot_seen_[slot] = slot_stamp_;
    const double add = addedTime(a, r, k, t);
    if (add < slot_add_[a]) {
      slot_add_[a] = add;
      slot_at_[a] = k;
    }
  };
  for (int a : allowed) {
    const Route& r = s.routes[a];
    if (r.size() <= kWholeRoute) {
      std::tie(slot_add_[a], slot_at_[a]) = cheapestSlot(a, r, t);  // every slot (t has no pairs)
      continue;
    }
    slot_add_[a] = std::numeric_limits<double>::infinity();
    consider(a, 0);
    consider(a, r.size());
  }
  int seen = 0;
  const int g = groups_.group_of[t];
  for (int y : near_[t]) {
    if (seen >= kNearSlots) break;
    const int a = route_of_[y];
    if (a < 0 || y == t || !canTake(a, g)) continue;
    ++seen;
    if (s.routes[a].size() <= kWholeRoute) continue;  // scanned whole above
    consider(a, static_cast<std::size_t>(pos_[y]));
    consider(a, static_cast<std::size_t>(pos_[y]) + 1);
  }
}

// Inserts group g where the objective grows least (then the added time is least) among the
// agents that can take it: its tasks in order, each at its cheapest slot on that agent.
void EnhancedSearch::insertBest(State& s, int g) {
  const auto& members = groups_.members[g];
  const bool single = members.size() == 1 && relatives_[members.front()].empty();
  if (single) nearSlots(s, members.front(), capable_[g]);
  int longest = -1;  // the two longest routes: the makespan of the others, for any agent
  double first = 0, second = 0;
  for (int b = 0; b < m_; ++b) {
    if (s.times[b] > first) {
      second = first;
      first = s.times[b];
      longest = b;
    } else if (s.times[b] > second) {
      second = s.times[b];
    }
  }
  double best_objective = std::numeric_limits<double>::infinity(), best_add = best_objective;
  int best_a = -1;
  std::size_t best_k = 0;
  for (int a : capable_[g]) {
    double add = 0;
    std::size_t k = 0;
    if (single) {
      add = slot_add_[a];
      k = slot_at_[a];
    } else if (members.size() == 1) {
      std::tie(add, k) = cheapestSlot(a, s.routes[a], members.front());
    } else {
      scratch_ = s.routes[a];
      for (int t : members) {
        const auto slot = cheapestSlot(a, scratch_, t);
        scratch_.insert(scratch_.begin() + static_cast<long>(slot.second), t);
      }
      add = routeTime(a, scratch_) - s.times[a];
    }
    const double others = a == longest ? second : first;
    const double objective = glocal::objectiveOf(p_, std::max(others, s.times[a] + add), s.total + add);
    if (objective < best_objective - kEps || (objective <= best_objective + kEps && add < best_add)) {
      best_objective = objective;
      best_add = add;
      best_a = a;
      best_k = k;
    }
  }
  Route& r = s.routes[best_a];
  std::size_t from = best_k;
  if (members.size() == 1) {
    r.insert(r.begin() + static_cast<long>(best_k), members.front());
  } else {
    for (int t : members) {
      const auto slot = cheapestSlot(best_a, r, t);
      r.insert(r.begin() + static_cast<long>(slot.second), t);
      from = std::min(from, slot.second);
    }
  }
  place(best_a, r, from);
  for (int t : members) markAround(r, static_cast<std::size_t>(pos_[t]));
  touched_[best_a] = 1;
  s.times[best_a] += best_add;
  s.total += best_add;
}

EnhancedSearch::State EnhancedSearch::initial() {
  State s;
  s.routes.assign(m_, {});
  s.times.assign(m_, 0);
  refresh(s);
  std::vector<int> order(groups_.size());
  std::iota(order.begin(), order.end(), 0);
  for (int i = static_cast<int>(order.size()) - 1; i > 0; --i) std::swap(order[i], order[rng_.below(static_cast<std::uint32_t>(i + 1))]);
  std::fill(route_of_.begin(), route_of_.end(), -1);
  for (int g : order) insertBest(s, g);
  // Until a pass from every task finds nothing: a reversal can open a move to a task whose own
  // edges it left alone, which the marks alone would not look at again.
  for (int a = 0; a < m_; ++a) {
    do {
      for (int t : s.routes[a]) marked_[t] = 1;
    } while (twoOpt(a, s.routes[a]) > 0);
  }
  refresh(s);
  return s;
}

// Ruin (random or related tasks, biased to the longest route; whole groups) and recreate.
void EnhancedSearch::move(State& s) {
  for (int a = 0; a < m_; ++a) place(a, s.routes[a]);  // s need not be the last state seen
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
    // The tasks next to a removed one get a new edge: mark them for the 2-opt.
    for (std::size_t k = 0; k < r.size(); ++k) {
      if (!removed_mark_[r[k]]) continue;
      touched_[a] = 1;
      route_of_[r[k]] = -1;
      if (k > 0 && !removed_mark_[r[k - 1]]) marked_[r[k - 1]] = 1;
      if (k + 1 < r.size() && !removed_mark_[r[k + 1]]) marked_[r[k + 1]] = 1;
    }
    if (!touched_[a]) continue;
    r.erase(std::remove_if(r.begin(), r.end(), [&](int t) { return removed_mark_[t] != 0; }), r.end());
    place(a, r);
  }
  retime(s, &touched_);
  for (int i = static_cast<int>(removed_groups_.size()) - 1; i > 0; --i) {
    std::swap(removed_groups_[i], removed_groups_[rng_.below(static_cast<std::uint32_t>(i + 1))]);
  }
  for (int g : removed_groups_) {
    insertBest(s, g);
    for (int u : groups_.members[g]) removed_mark_[u] = 0;
  }
  // Re-optimise the routes that lost or gained tasks, from the tasks whose edges changed.
  for (int a = 0; a < m_; ++a) {
    if (touched_[a]) twoOpt(a, s.routes[a]);
  }
  retime(s, &touched_);
  // Now and then, move whole stretches between the longest route and another (2-opt*): the
  // partition a few reinserted tasks cannot change. Rarely, because a call looks from every task
  // of the longest route.
  if (rng_.chance(kExchangeChance)) exchangeTails(s);
}

}  // namespace glocal_planner
