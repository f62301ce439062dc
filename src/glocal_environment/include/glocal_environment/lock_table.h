#pragma once
// The environment's locks (paper section VI.A): one negotiation lock per task, so two agents
// never negotiate the same task, and one planner lock, so nobody calls the planner while a call
// is pending. Acquire is idempotent for the holder. Thread-safe: every call is atomic, so the
// locks stay exclusive whatever threads serve the lock services.
#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace glocal_environment {

struct LockResult {
  bool granted = false;
  std::string holder;  // after the call; empty when free
};

class LockTable {
 public:
  LockResult acquireTask(const std::string& agent, const std::string& task);
  LockResult releaseTask(const std::string& agent, const std::string& task);
  // Task locks last for the negotiation round of one tick; the environment clears them when the
  // next tick's states are in, so a task negotiated once is not negotiated again in that round.
  void clearTaskLocks();
  // A failed agent gives up every task lock it holds, so a survivor can negotiate those tasks
  // at once. (Its planner lock, if any, stays until the plan it asked for arrives: that plan
  // still comes, and a second call meanwhile would be refused by the planner.) Returns the
  // tasks released.
  std::vector<std::string> releaseTasksOf(const std::string& agent);

  LockResult acquirePlanner(const std::string& agent);
  LockResult releasePlanner(const std::string& agent);
  // The new plan has been delivered: whoever holds the planner lock loses it.
  void plannerDone();
  bool plannerLocked() const;
  std::string plannerHolder() const;
  std::string taskHolder(const std::string& task) const;  // empty when free

 private:
  mutable std::mutex mutex_;
  std::map<std::string, std::string> tasks_;  // task -> holder
  std::string planner_;
};

}  // namespace glocal_environment
