#include "glocal_planner/enhanced_planner.h"

#include <algorithm>
#include <chrono>
#include <limits>
#include <utility>

#include "glocal_core/rng.h"
#include "glocal_core/routes.h"
#include "glocal_core/travel_table.h"
#include "glocal_planner/enhanced_search.h"

namespace glocal_planner {

namespace {
// Acceptance: a worse candidate is kept when within this fraction of the current objective
// (times a uniform draw), shrinking linearly to zero over the budget.
constexpr double kTolerance = 0.04;
// Iterations without a new best after which the search goes back to the best state; the
// kReturnsBeforeFreshStart-th time in a row it starts afresh from a new greedy insertion
// instead (a basin the returns cannot leave; the best is kept).
// 10,000 since the tail exchanges (enhanced_tail_exchange.cpp) reach a basin's bottom sooner:
// at 20,000, berlin52 with 3 salesmen ended 1.4 % above its best-known on 7 of 16 seeds of
// 300,000 iterations, at 10,000 on 2.
constexpr long kReturnAfter = 10000;
constexpr int kReturnsBeforeFreshStart = 3;
}  // namespace

PlanResult planEnhanced(const glocal::PlanningProblem& problem, const GaParams& params) {
  using Clock = std::chrono::steady_clock;
  const auto started = Clock::now();
  glocal::Rng rng(params.seed);
  PlanResult result;
  EnhancedSearch search(problem, rng);
  EnhancedSearch::State current = search.initial();
  EnhancedSearch::State best = current;
  result.best_initial_objective = current.objective;
  const long iterations = 10L * params.generations;
  const bool limited = params.time_limit_s > 0;
  const auto deadline = started + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(params.time_limit_s));
  EnhancedSearch::State candidate;
  long done = 0, since_best = 0;
  int returns = 0;
  for (; done < iterations || limited; ++done) {
    if (limited && (done & 15) == 0 && Clock::now() >= deadline) break;
    if (!limited && done >= iterations) break;
    candidate = current;  // assignment reuses candidate's buffers: no allocation per iteration
    search.move(candidate);
    // Accept equal-or-better, and slightly worse ones with a tolerance that shrinks to zero.
    const double progress = limited ? std::chrono::duration<double>(Clock::now() - started).count() / params.time_limit_s
                                    : static_cast<double>(done) / static_cast<double>(iterations);
    const double tolerance = kTolerance * std::max(0.0, 1.0 - progress);
    ++since_best;
    if (EnhancedSearch::better(candidate, current) || candidate.objective <= current.objective * (1.0 + tolerance * rng.uniform())) {
      std::swap(current, candidate);
      if (EnhancedSearch::better(current, best)) {
        best = current;
        since_best = 0;
        returns = 0;
      }
    }
    if (since_best > kReturnAfter) {
      since_best = 0;
      if (++returns < kReturnsBeforeFreshStart) {
        current = best;
      } else {
        current = search.initial();
        returns = 0;
      }
    }
  }
  result.routes = best.routes;
  const glocal::TravelTable table(problem);
  const glocal::RouteScore score = glocal::score(problem, table, result.routes);
  result.makespan_s = score.makespan_s;
  result.objective = score.objective;
  result.generations = static_cast<int>(std::min<long>(done, std::numeric_limits<int>::max()));
  result.wall_time_s = std::chrono::duration<double>(Clock::now() - started).count();
  return result;
}

}  // namespace glocal_planner
