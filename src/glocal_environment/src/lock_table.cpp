#include "glocal_environment/lock_table.h"

namespace glocal_environment {

LockResult LockTable::acquireTask(const std::string& agent, const std::string& task) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto [it, inserted] = tasks_.emplace(task, agent);
  return LockResult{inserted || it->second == agent, it->second};
}

LockResult LockTable::releaseTask(const std::string& agent, const std::string& task) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = tasks_.find(task);
  if (it == tasks_.end()) return LockResult{false, ""};
  if (it->second != agent) return LockResult{false, it->second};
  tasks_.erase(it);
  return LockResult{true, ""};
}

LockResult LockTable::acquirePlanner(const std::string& agent) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (planner_.empty()) planner_ = agent;
  return LockResult{planner_ == agent, planner_};
}

LockResult LockTable::releasePlanner(const std::string& agent) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (planner_ != agent) return LockResult{false, planner_};
  planner_.clear();
  return LockResult{true, ""};
}

void LockTable::clearTaskLocks() {
  std::lock_guard<std::mutex> lock(mutex_);
  tasks_.clear();
}

std::vector<std::string> LockTable::releaseTasksOf(const std::string& agent) {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::string> released;
  for (auto it = tasks_.begin(); it != tasks_.end();) {
    if (it->second == agent) {
      released.push_back(it->first);
      it = tasks_.erase(it);
    } else {
      ++it;
    }
  }
  return released;
}

void LockTable::plannerDone() {
  std::lock_guard<std::mutex> lock(mutex_);
  planner_.clear();
}

bool LockTable::plannerLocked() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return !planner_.empty();
}

std::string LockTable::plannerHolder() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return planner_;
}

std::string LockTable::taskHolder(const std::string& task) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = tasks_.find(task);
  return it == tasks_.end() ? "" : it->second;
}

}  // namespace glocal_environment
