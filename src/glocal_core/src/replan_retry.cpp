#include "glocal_core/replan_retry.h"

namespace glocal {

ReplanFollowUp followReplan(ReplanPort& port, std::uint32_t tick, bool requested, const ReplanRetryPolicy& policy) {
  ReplanFollowUp out;
  double pause_s = policy.first_pause_s;
  for (int attempt = 0;; ++attempt) {
    if (requested && port.awaitPlan(tick, policy.timeout_s)) {
      out.served = true;
      return out;
    }
    if (attempt >= policy.retries || !port.pause(pause_s)) return out;
    pause_s *= 2;
    requested = port.requestReplan(tick);
    ++out.requests;
  }
}

}  // namespace glocal
