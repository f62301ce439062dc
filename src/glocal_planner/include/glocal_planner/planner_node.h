#pragma once
// ROS wrapper of the GA: plans the mission at start-up (plan 0, latched on `plan`) and serves
// `request_replan`. A re-plan is computed on a worker thread from the first world state after
// the request in which the agents have stopped, then published on `plan`.
#include <glocal_msgs/RequestReplan.h>
#include <glocal_msgs/WorldState.h>
#include <ros/ros.h>

#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "glocal_core/message_loss.h"
#include "glocal_core/mission.h"
#include "glocal_core/replan_timing.h"
#include "glocal_planner/ga_params.h"
#include "glocal_ros/link_watch.h"
#include "glocal_ros/senders.h"

namespace glocal_planner {

class PlannerNode {
 public:
  PlannerNode(ros::NodeHandle& nh, ros::NodeHandle& nh_private);
  ~PlannerNode();
  int exitCode() const { return exit_code_; }

 private:
  struct Request {
    std::uint32_t tick = 0;
    std::uint32_t effective_tick = 0;
    std::uint64_t plan_id = 0;
    std::optional<glocal_msgs::WorldState> world;  // set when the state to plan from is in
  };

  // Taken only from a mission agent or the environment in its own name (glocal_ros/senders.h).
  bool onRequest(ros::ServiceEvent<glocal_msgs::RequestReplan::Request, glocal_msgs::RequestReplan::Response>& event);
  void onWorld(const ros::MessageEvent<const glocal_msgs::WorldState>& event);  // from the environment only
  void planFrom(const glocal_msgs::WorldState& world);
  static bool lockedFor(const glocal_msgs::WorldState& world, std::uint32_t tick);
  std::string outOfTime(std::uint32_t tick) const;  // why a request's tick cannot be served now, or ""
  void workerLoop();

  ros::NodeHandle nh_;
  glocal_ros::Senders senders_{nh_};
  glocal::Mission mission_;
  GaParams ga_;
  glocal::ReplanTiming timing_;
  ros::Publisher plan_pub_;
  ros::Subscriber world_sub_;
  std::unique_ptr<glocal_ros::LinkWatch> link_watch_;  // world_state, for good (after the subscriber)
  ros::ServiceServer replan_srv_;
  std::uint64_t plans_made_ = 1;  // plan 0 is the initial one
  std::atomic<int> exit_code_{0};  // written by the worker thread

  std::thread worker_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::optional<Request> request_;  // the one re-plan being prepared or computed
  long long last_served_tick_ = -1;
  // The latest world state (latched): a planner that respawned gets it once, before the retried
  // request that needs it, and no newer one comes while the clock waits for the plan.
  std::optional<glocal_msgs::WorldState> latest_world_;
  std::unique_ptr<glocal::MessageLoss> loss_;  // world states dropped on receipt (fault parameter)  // requested_tick of the last plan published
  bool stopping_ = false;
};

}  // namespace glocal_planner
