#include "glocal_environment/orphaned_replan.h"

namespace glocal_environment {

bool OrphanedReplan::requestReplan(std::uint32_t tick) {
  const int starts = session_.plannerStarts();
  const bool ok = request_(tick);
  if (ok) starts_at_request_ = starts;
  return ok;
}

bool OrphanedReplan::awaitPlan(std::uint32_t /*tick*/, double timeout_s) {
  return session_.awaitPlan(starts_at_request_, timeout_s);
}

bool OrphanedReplan::follow(std::uint32_t tick, const glocal::ReplanRetryPolicy& policy) {
  const bool requested = requestReplan(tick);
  const glocal::ReplanFollowUp follow = glocal::followReplan(*this, tick, requested, policy);
  if (follow.served || session_.finished()) return false;
  return session_.abortUnservedReplan(tick);
}

void OrphanedReplanFollower::follow(std::uint32_t tick, const glocal::ReplanRetryPolicy& policy) {
  join();
  thread_ = std::thread([this, tick, policy] {
    OrphanedReplan follower(session_, request_);
    if (follower.follow(tick, policy)) aborted_();
  });
}

}  // namespace glocal_environment
