#include <algorithm>

#include "glocal_planner/evaluator.h"

namespace glocal_planner {

namespace {
// The bound's slack, relative to the route time it bounds. Two roundings separate it from the
// child's computed time: each route time is a float sum of L non-negative legs (within (L - 1) *
// 2^-53 of its real value: 1.2e-10 for a million genes), and the float travel times obey the
// triangle inequality only up to a few ulps of the leg an insertion replaces (at most the parent
// route's time, since legs are non-negative) per inserted run. 1e-9 covers both with room.
constexpr double kMargin = 1e-9;
}  // namespace

double Evaluator::shrinkBound(const Mutator::Sketch& sketch, const Genes& parent, const Starts& parent_starts,
                              const double* parent_times) const {
  // Each kept segment is its parent's route with some of the victim's tasks inserted. Inserting a
  // run of tasks between p and q replaces leg(p, q) by the legs through the run; travel times are
  // straight-line distances / v_max (TravelTable), a metric, so the drive never shrinks and the
  // route grows by at least the run's durations (also at a route's end, with or without the drive
  // home). A segment receiving nothing keeps its exact time; the victim's route is gone (its
  // inserted_s is -infinity). The mutator sums the durations as it draws: one pass here.
  double best = idle_floor_;
  for (std::size_t s = 0; s < parent_starts.size(); ++s) {
    best = std::max(best, parent_times[codec_.agentOf(parent[parent_starts[s]])] + sketch.inserted_s[s]);
  }
  return best - kMargin * best;
}

}  // namespace glocal_planner
