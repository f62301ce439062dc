#pragma once
// ROS wrapper of the environment: merges agent states into the world-state broadcast each
// tick, injects failures (eq. 5) and tells the agents one by one, serves the task and planner
// locks, and ends the mission with the result.
#include <glocal_msgs/AgentState.h>
#include <glocal_msgs/LockPlanner.h>
#include <glocal_msgs/LockTask.h>
#include <glocal_msgs/Plan.h>
#include <ros/ros.h>

#include <map>
#include <memory>
#include <optional>

#include "glocal_core/mission.h"
#include "glocal_core/run_config.h"
#include "glocal_environment/failure_injector.h"
#include "glocal_environment/lock_table.h"
#include "glocal_environment/mission_result.h"
#include "glocal_environment/world_book.h"

namespace glocal_environment {


class EnvironmentNode {
 public:
  EnvironmentNode(ros::NodeHandle& nh, ros::NodeHandle& nh_private);
  int exitCode() const { return exit_code_; }

 private:
  void loadParams(ros::NodeHandle& nh, ros::NodeHandle& nh_private);
  void onAgentState(const glocal_msgs::AgentState& state);
  void onPlan(const glocal_msgs::Plan& plan);
  bool onLockTask(glocal_msgs::LockTask::Request& req, glocal_msgs::LockTask::Response& res);
  bool onLockPlanner(glocal_msgs::LockPlanner::Request& req, glocal_msgs::LockPlanner::Response& res);
  void checkReady(const ros::WallTimerEvent&);
  void watchdog(const ros::WallTimerEvent&);
  void tryProcess();
  void processTick(std::uint32_t tick);
  void injectFailure(std::uint32_t tick);
  void publishWorld(std::uint32_t tick);
  void finish();

  ros::NodeHandle nh_;
  glocal::RunConfig params_;  // run-wide and environment/ parameters, validated
  std::uint64_t seed_ = 1;
  glocal::Mission mission_;
  std::unique_ptr<WorldBook> world_;
  std::unique_ptr<FailureInjector> injector_;
  LockTable locks_;
  MissionResult result_;

  ros::Publisher world_pub_, report_pub_, failure_pub_, result_pub_;
  ros::Subscriber state_sub_, plan_sub_;
  ros::ServiceServer lock_task_srv_, lock_planner_srv_;
  std::vector<ros::ServiceClient> notify_;  // by mission agent index
  ros::WallTimer ready_timer_, watchdog_timer_, shutdown_timer_;
  ros::WallTime started_, last_progress_;
  bool ready_ = false;
  bool finished_ = false;
  int exit_code_ = 0;

  std::uint32_t current_tick_ = 0;                // tick whose states are being collected
  std::map<int, AgentReport> reports_;            // states of current_tick_ so far
  std::optional<std::uint32_t> reschedule_at_{0};  // tick at which to schedule the next failure

  // The failure of the negotiation round under way, until it is classified.
  std::optional<std::size_t> open_failure_;       // index into result_.failures
  bool replan_pending_ = false;
  std::uint32_t replan_requested_tick_ = 0;
  std::optional<glocal_msgs::Plan> replan_;       // the plan answering the pending request
  std::uint32_t last_processed_tick_ = 0;
};

}  // namespace glocal_environment
