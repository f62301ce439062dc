#include "glocal_agent/willingness.h"

#include <algorithm>
#include <limits>

#include "glocal_core/travel.h"

namespace glocal_agent {

double willingness(glocal::CapabilityMask capabilities, int task_capability, double disposition) {
  return glocal::canDo(capabilities, task_capability) ? std::clamp(disposition, -1.0, 1.0) : -1.0;
}

double utility(const glocal::Vec2& agent, const std::vector<glocal::Vec2>& allocated, const glocal::Vec2& task,
               const glocal::GridTravel* map) {
  double d = glocal::travelDistance(map, agent, task);
  for (const auto& p : allocated) d = std::min(d, glocal::travelDistance(map, p, task));
  return 1.0 / std::max(d, kMinUtilityDistance_m);
}

std::optional<Reply> chooseWinner(const std::vector<Reply>& replies) {
  std::optional<Reply> best;
  for (const Reply& r : replies) {
    if (r.willingness < 0.0) continue;
    if (!best || r.value() > best->value() || (r.value() == best->value() && r.agent < best->agent)) best = r;
  }
  return best;
}

bool enoughReplies(ReplyPolicy policy, std::size_t received, std::size_t expected) {
  if (policy == ReplyPolicy::First) return received > 0 || expected == 0;
  return received >= expected;
}

}  // namespace glocal_agent
