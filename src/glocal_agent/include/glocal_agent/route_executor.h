#pragma once
// Motion and work of one agent along its route, one tick at a time: travel at v_max, then work
// the task's duration on site, then the next task, until the tick's time is used up.
#include <deque>
#include <vector>

#include "glocal_core/mission.h"

namespace glocal_agent {

class RouteExecutor {
 public:
  RouteExecutor(const glocal::Mission& mission, glocal::Vec2 start);

  // Replace the route (tasks in order); work on the current task is kept only if it stays first.
  void setRoute(const std::vector<int>& tasks);
  // Insert a task where it lengthens the route least; never before a task whose work has begun.
  void insertCheapest(int task);
  // Drop tasks that are known to be complete (by anyone).
  void dropCompleted(const std::vector<bool>& completed);
  void clear();

  // Advance by dt seconds; returns the tasks completed during it, in order.
  std::vector<int> advance(double dt_s);

  const glocal::Vec2& position() const { return position_; }
  const std::deque<int>& route() const { return route_; }
  int currentTask() const { return route_.empty() ? -1 : route_.front(); }
  double workDone() const { return work_done_s_; }
  bool empty() const { return route_.empty(); }

 private:
  const glocal::Mission& mission_;
  glocal::Vec2 home_;  // start position: where a closed tour ends
  glocal::Vec2 position_;
  std::deque<int> route_;
  double work_done_s_ = 0.0;  // on route_.front(), once there
};

}  // namespace glocal_agent
