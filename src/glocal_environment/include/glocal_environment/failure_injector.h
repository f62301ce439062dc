#pragma once
// Failure injection of the paper (section VI.A, eq. 5): the failure tick is
// t_f = randint(0.2 m_D, 0.8 m_D) + t_rp, with m_D the estimated mission duration from the last
// re-plan and t_rp the tick of that re-plan; the victim is a random executing agent whose loss
// leaves the mission feasible. Seeded: the same seed gives the same failures.
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "glocal_core/rng.h"

namespace glocal_environment {

class FailureInjector {
 public:
  FailureInjector(int failures, std::uint64_t seed, double window_low = 0.2, double window_high = 0.8);

  // After the initial plan or a repair: schedule the next failure from the estimated remaining
  // duration m_D [ticks] and the re-plan tick t_rp. Does nothing once all failures are injected.
  void schedule(std::uint32_t t_rp, double m_d_ticks);
  bool due(std::uint32_t tick) const;
  std::optional<std::uint32_t> nextTick() const { return next_; }
  // Picks the victim among candidates (sorted agent indices) and counts the failure.
  int inject(const std::vector<int>& candidates);
  // Partial failures (environment/failure_kind): picks one (agent, capability) of `candidates`
  // and counts the failure.
  std::pair<int, int> injectPartial(const std::vector<std::pair<int, int>>& candidates);
  // failure_kind mixed: whether this failure is partial (one fair draw).
  bool drawPartial() { return rng_.below(2) == 1; }
  int injected() const { return injected_; }
  int planned() const { return failures_; }

 private:
  int failures_;
  double low_, high_;
  glocal::Rng rng_;
  std::optional<std::uint32_t> next_;
  int injected_ = 0;
};

}  // namespace glocal_environment
