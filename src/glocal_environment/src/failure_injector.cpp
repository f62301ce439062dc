#include "glocal_environment/failure_injector.h"

#include <cmath>
#include <stdexcept>

namespace glocal_environment {

FailureInjector::FailureInjector(int failures, std::uint64_t seed, double window_low, double window_high)
    : failures_(failures), low_(window_low), high_(window_high), rng_(seed) {
  if (failures < 0) throw std::invalid_argument("failures must be >= 0");
  if (!(window_low >= 0.0 && window_low <= window_high)) throw std::invalid_argument("need 0 <= window_low <= window_high");
}

void FailureInjector::schedule(std::uint32_t t_rp, double m_d_ticks) {
  next_.reset();
  if (injected_ >= failures_) return;
  const auto lo = static_cast<long long>(std::ceil(low_ * m_d_ticks));
  const auto hi = std::max(lo, static_cast<long long>(std::floor(high_ * m_d_ticks)));
  next_ = static_cast<std::uint32_t>(t_rp + rng_.between(lo, hi));
}

bool FailureInjector::due(std::uint32_t tick) const { return next_ && injected_ < failures_ && tick >= *next_; }

int FailureInjector::inject(const std::vector<int>& candidates) {
  if (candidates.empty()) throw std::invalid_argument("no failure candidate");
  ++injected_;
  next_.reset();
  return candidates[rng_.below(static_cast<std::uint32_t>(candidates.size()))];
}

std::pair<int, int> FailureInjector::injectPartial(const std::vector<std::pair<int, int>>& candidates) {
  if (candidates.empty()) throw std::invalid_argument("no partial failure candidate");
  ++injected_;
  next_.reset();
  return candidates[rng_.below(static_cast<std::uint32_t>(candidates.size()))];
}

}  // namespace glocal_environment
