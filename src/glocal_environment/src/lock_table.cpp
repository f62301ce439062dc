#include "glocal_environment/lock_table.h"

namespace glocal_environment {

LockResult LockTable::acquireTask(const std::string& agent, const std::string& task) {
  auto [it, inserted] = tasks_.emplace(task, agent);
  return LockResult{inserted || it->second == agent, it->second};
}

LockResult LockTable::releaseTask(const std::string& agent, const std::string& task) {
  auto it = tasks_.find(task);
  if (it == tasks_.end()) return LockResult{false, ""};
  if (it->second != agent) return LockResult{false, it->second};
  tasks_.erase(it);
  return LockResult{true, ""};
}

LockResult LockTable::acquirePlanner(const std::string& agent) {
  if (planner_.empty()) planner_ = agent;
  return LockResult{planner_ == agent, planner_};
}

LockResult LockTable::releasePlanner(const std::string& agent) {
  if (planner_ != agent) return LockResult{false, planner_};
  planner_.clear();
  return LockResult{true, ""};
}

}  // namespace glocal_environment
