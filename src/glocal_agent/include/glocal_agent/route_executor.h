#pragma once
// Motion and work of one agent along its route, one tick at a time: travel at its speed (v_max
// unless the mission gives it one), then work the task's duration on site, then the next task,
// until the tick's time is used up. With destination depots, an agent whose route is done drives
// on to the depot nearest to it (docs/design.md §14).
#include <deque>
#include <optional>
#include <vector>

#include "glocal_core/mission.h"
#include "glocal_core/run_config.h"

namespace glocal_agent {

// What a robot's navigation says at a tick (motion: navigation, docs/robots.md): where tf puts
// it, and the outcome of its last goal that ended — reached (the action SUCCEEDED) or failed
// (ABORTED or REJECTED) — by the goal's position, or none while the goal is under way.
struct NavigationSample {
  glocal::Vec2 pose;
  std::optional<glocal::Vec2> reached;
  std::optional<glocal::Vec2> failed;
};

// Whether a navigation outcome is about the point `b`: goals are sent to a task's (or depot's)
// own coordinates, so a micrometre tells them apart.
bool samePlace(const std::optional<glocal::Vec2>& a, const glocal::Vec2& b);

// One tick driven by a robot's navigation (RouteExecutor::advanceNavigated).
struct NavigatedStep {
  std::vector<int> done;             // tasks completed, in order
  std::vector<int> blocked;          // tasks whose goal failed: dropped from the route
  std::optional<glocal::Vec2> goal;  // where the robot must drive now; none: stand still
};

class RouteExecutor {
 public:
  // `speed` [m/s]: 0 for the mission's v_max.
  RouteExecutor(const glocal::Mission& mission, glocal::Vec2 start, double speed = 0.0);

  // Replace the route (tasks in order); work on the current task is kept only if it stays first.
  void setRoute(const std::vector<int>& tasks);
  // Insert a task where it lengthens the route least; never before a task whose work has begun.
  void insertCheapest(int task);
  // Insert linked tasks (docs/design.md §14) in their order: each where it lengthens the route
  // least after the one before it and before the next one already in the route, so the route
  // holds them in this order.
  void insertInOrder(const std::vector<int>& tasks);
  // Append tasks at the end of the route, in this order (the ablation of cheapest insertion);
  // linked tasks of which one is in the route already go by insertInOrder, to keep their order.
  void append(const std::vector<int>& tasks);
  // A won unit (one task, or linked tasks in their order) joins the route by the rule of
  // agent/won_task_insertion: appended, or where it lengthens the route least (in its order).
  // AgentCore's winners and the adaptive forecast both take their tasks through this.
  void take(const std::vector<int>& unit, glocal::WonTaskInsertion rule);
  // Drop tasks that are known to be complete (by anyone).
  void dropCompleted(const std::vector<bool>& completed);
  void clear();

  // Advance by dt seconds; returns the tasks completed during it, in order. With `to_depot` and a
  // mission with depots, time left after the last task drives the agent to its nearest depot.
  std::vector<int> advance(double dt_s, bool to_depot = false);
  // The same tick with the robot driven by its navigation instead of this model: it stands where
  // the sample's pose says; it works on its current task once it has reached the task's place
  // (the goal there succeeded), and completes it after the task's duration on site; a goal there
  // that failed drops the task as blocked and the next one is pursued. With `to_depot`, a robot
  // done with its route drives to its nearest depot.
  NavigatedStep advanceNavigated(double dt_s, const NavigationSample& nav, bool to_depot = false);
  // At a destination depot with nothing left to do (always true for a mission without depots
  // once the route is done).
  bool arrived() const;

  const glocal::Vec2& position() const { return position_; }
  const std::deque<int>& route() const { return route_; }
  int currentTask() const { return route_.empty() ? -1 : route_.front(); }
  double workDone() const { return work_done_s_; }
  bool empty() const { return route_.empty(); }

 private:
  const glocal::Mission& mission_;
  glocal::Vec2 home_;  // start position: where a closed tour ends
  glocal::Vec2 position_;
  double speed_;  // [m/s]
  std::deque<int> route_;
  // Where the cheapest-insertion cost puts `p` at position k: the extra distance.
  double insertionCost(std::size_t k, const glocal::Vec2& p) const;
  // The position in [first, last] where `task` lengthens the route least.
  std::size_t cheapestPosition(std::size_t first, int task, std::size_t last) const;
  void driveToDepot(double budget_s);
  double work_done_s_ = 0.0;  // on route_.front(), once there
};

}  // namespace glocal_agent
