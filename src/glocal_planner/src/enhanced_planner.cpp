#include "glocal_planner/enhanced_planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>

#include "glocal_core/rng.h"
#include "glocal_core/routes.h"
#include "glocal_core/travel_table.h"

namespace glocal_planner {

namespace {

using glocal::Route;

class Search {
 public:
  Search(const glocal::PlanningProblem& p, glocal::Rng& rng) : p_(p), table_(p), rng_(rng) {
    n_ = static_cast<int>(p.tasks.size());
    m_ = static_cast<int>(p.agents.size());
    for (int t = 0; t < n_; ++t) {
      for (int a = 0; a < m_; ++a) {
        if (glocal::canDo(p.agents[a].capabilities, p.tasks[t].capability)) capable_[t].push_back(a);
      }
    }
    // Nearest tasks of every task, for "related" removals.
    near_.resize(n_);
    for (int t = 0; t < n_; ++t) {
      near_[t].resize(n_);
      std::iota(near_[t].begin(), near_[t].end(), 0);
      std::sort(near_[t].begin(), near_[t].end(), [&](int a, int b) { return table_.time(t, a) < table_.time(t, b); });
    }
  }

  struct State {
    std::vector<Route> routes;
    std::vector<double> times;
    double makespan = 0;
    double total = 0;
  };

  double routeTime(int a, const Route& r) const { return glocal::routeTime(p_, table_, a, r); }

  void refresh(State& s) const {
    s.makespan = 0;
    s.total = 0;
    for (int a = 0; a < m_; ++a) {
      s.times[a] = routeTime(a, s.routes[a]);
      s.makespan = std::max(s.makespan, s.times[a]);
      s.total += s.times[a];
    }
  }

  static bool better(const State& a, const State& b) {
    constexpr double kEps = 1e-9;
    return a.makespan < b.makespan - kEps || (a.makespan <= b.makespan + kEps && a.total < b.total - kEps);
  }

  // Where inserting `t` raises the makespan least (then adds least time); applies it.
  void insertBest(State& s, int t) const {
    double best_max = std::numeric_limits<double>::infinity(), best_add = best_max;
    int best_a = -1;
    std::size_t best_k = 0;
    for (int a : capable_.at(t)) {
      const Route& r = s.routes[a];
      double others = 0;  // makespan of the other routes
      for (int b = 0; b < m_; ++b) {
        if (b != a) others = std::max(others, s.times[b]);
      }
      for (std::size_t k = 0; k <= r.size(); ++k) {
        const int before = k == 0 ? table_.startNode(a) : r[k - 1];
        double add = table_.time(before, t) + p_.tasks[t].duration_s;
        if (k < r.size()) {
          add += table_.time(t, r[k]) - table_.time(before, r[k]);
        } else if (p_.return_to_start) {
          add += table_.time(t, table_.homeNode(a)) - table_.time(before, table_.homeNode(a));
        }
        const double new_max = std::max(others, s.times[a] + add);
        if (new_max < best_max - 1e-9 || (new_max <= best_max + 1e-9 && add < best_add)) {
          best_max = new_max;
          best_add = add;
          best_a = a;
          best_k = k;
        }
      }
    }
    Route& r = s.routes[best_a];
    r.insert(r.begin() + static_cast<long>(best_k), t);
    s.times[best_a] += best_add;
  }

  // 2-opt on one route (durations do not depend on the order, only travel does).
  void twoOpt(int a, Route& r) const {
    bool improved = true;
    const int len = static_cast<int>(r.size());
    auto node = [&](int i) { return i < 0 ? table_.startNode(a) : r[i]; };
    while (improved) {
      improved = false;
      for (int i = -1; i < len - 1; ++i) {
        for (int j = i + 2; j <= len; ++j) {
          // reverse r[i+1 .. j-1]; edges (node(i), r[i+1]) and (r[j-1], after)
          const int x1 = node(i), x2 = r[i + 1], y1 = r[j - 1];
          double before = table_.time(x1, x2), after = table_.time(x1, y1);
          if (j < len) {
            before += table_.time(y1, r[j]);
            after += table_.time(x2, r[j]);
          } else if (p_.return_to_start) {
            before += table_.time(y1, table_.homeNode(a));
            after += table_.time(x2, table_.homeNode(a));
          }
          if (after < before - 1e-9) {
            std::reverse(r.begin() + i + 1, r.begin() + j);
            improved = true;
          }
        }
      }
    }
  }

  State initial() {
    State s;
    s.routes.assign(m_, {});
    s.times.assign(m_, 0);
    for (int a = 0; a < m_; ++a) s.times[a] = routeTime(a, s.routes[a]);
    std::vector<int> order(n_);
    std::iota(order.begin(), order.end(), 0);
    for (int i = n_ - 1; i > 0; --i) std::swap(order[i], order[rng_.below(static_cast<std::uint32_t>(i + 1))]);
    for (int t : order) insertBest(s, t);
    for (int a = 0; a < m_; ++a) twoOpt(a, s.routes[a]);
    refresh(s);
    return s;
  }

  // Ruin (random or related tasks, biased to the longest route) and recreate.
  void move(State& s) {
    const int q = std::min(n_, 2 + static_cast<int>(rng_.below(static_cast<std::uint32_t>(std::max(2, n_ / 8)))));
    std::vector<char> removed(n_, 0);
    removed_.clear();
    if (rng_.chance(0.5)) {
      // Related: a task of the longest route and its nearest neighbours.
      int longest = 0;
      for (int a = 1; a < m_; ++a) {
        if (s.times[a] > s.times[longest]) longest = a;
      }
      const Route& r = s.routes[longest];
      const int seed = r.empty() ? static_cast<int>(rng_.below(n_)) : r[rng_.below(static_cast<std::uint32_t>(r.size()))];
      for (int t : near_[seed]) {
        if (static_cast<int>(removed_.size()) >= q) break;
        if (rng_.chance(0.8)) {
          removed[t] = 1;
          removed_.push_back(t);
        }
      }
    } else {
      while (static_cast<int>(removed_.size()) < q) {
        const int t = static_cast<int>(rng_.below(n_));
        if (!removed[t]) {
          removed[t] = 1;
          removed_.push_back(t);
        }
      }
    }
    for (auto& r : s.routes) r.erase(std::remove_if(r.begin(), r.end(), [&](int t) { return removed[t]; }), r.end());
    for (int a = 0; a < m_; ++a) s.times[a] = routeTime(a, s.routes[a]);
    for (int i = static_cast<int>(removed_.size()) - 1; i > 0; --i) {
      std::swap(removed_[i], removed_[rng_.below(static_cast<std::uint32_t>(i + 1))]);
    }
    for (int t : removed_) insertBest(s, t);
    for (int a = 0; a < m_; ++a) twoOpt(a, s.routes[a]);
    refresh(s);
  }

 private:
  const glocal::PlanningProblem& p_;
  glocal::TravelTable table_;
  glocal::Rng& rng_;
  int n_ = 0, m_ = 0;
  std::map<int, std::vector<int>> capable_;
  std::vector<std::vector<int>> near_;
  std::vector<int> removed_;
};

}  // namespace

PlanResult planEnhanced(const glocal::PlanningProblem& problem, const GaParams& params) {
  using Clock = std::chrono::steady_clock;
  const auto started = Clock::now();
  glocal::Rng rng(params.seed);
  PlanResult result;
  Search search(problem, rng);
  Search::State current = search.initial();
  Search::State best = current;
  result.best_initial_makespan_s = current.makespan;
  const long iterations = 10L * params.generations;
  const bool limited = params.time_limit_s > 0;
  const auto deadline = started + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(params.time_limit_s));
  long done = 0;
  for (; done < iterations || limited; ++done) {
    if (limited && (done & 15) == 0 && Clock::now() >= deadline) break;
    if (!limited && done >= iterations) break;
    Search::State candidate = current;
    search.move(candidate);
    // Accept equal-or-better, and slightly worse ones with a tolerance that shrinks to zero.
    const double progress = limited ? std::chrono::duration<double>(Clock::now() - started).count() / params.time_limit_s
                                    : static_cast<double>(done) / static_cast<double>(iterations);
    const double tolerance = 0.02 * std::max(0.0, 1.0 - progress);
    if (Search::better(candidate, current) || candidate.makespan <= current.makespan * (1.0 + tolerance * rng.uniform())) {
      current = std::move(candidate);
      if (Search::better(current, best)) best = current;
    }
  }
  result.routes = best.routes;
  const glocal::TravelTable table(problem);
  result.makespan_s = glocal::makespan(problem, table, result.routes);
  result.generations = static_cast<int>(std::min<long>(done, std::numeric_limits<int>::max()));
  result.wall_time_s = std::chrono::duration<double>(Clock::now() - started).count();
  return result;
}

}  // namespace glocal_planner
