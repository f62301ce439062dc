#pragma once
// What an agent node tells about its robot after every tick: its glocal_msgs/AgentState on
// agent_state (latched: a respawned environment gets it when it subscribes anew), and the
// standard ROS outputs (docs/ros-api.md, "Standard outputs"), so stock RViz displays show a run:
// its pose as the tf2 frame map -> <robot>/base_footprint (REP 105 names),
// heading where it last moved, and its remaining route as nav_msgs/Path on <robot>/route (frame
// map): where it stands, then every corner of the way through its tasks (glocal::routeWaypoints).
// The route is built only while somebody subscribes.
//
// motion: navigation (docs/robots.md): the robot's own navigation publishes its tf, so this does
// not; after every tick it sends the robot the goal the route wants (NavigationClient) and tells
// the environment, on navigation_events, of a task the robot could not reach and of the robot's
// failure.
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <tf2_ros/transform_broadcaster.h>

#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "glocal_agent/agent_node_navigation.h"
#include "glocal_agent/agent_session.h"
#include "glocal_core/mission.h"
#include "glocal_core/run_config.h"

namespace glocal_agent {

class RobotOutputs {
 public:
  RobotOutputs(ros::NodeHandle& nh, const glocal::Mission& mission, const std::string& robot,
               const glocal::RunConfig& run);

  // After every tick (and again under message loss): the state, where the robot stands and
  // what it still has to do (current task first).
  void publish(const StateReport& state);
  std::uint32_t stateSubscribers() const { return state_pub_.getNumSubscribers(); }
  // motion: navigation: the robot's move_base and the environment are linked (always true otherwise).
  bool navigationReady() const {
    return !navigation_ || (navigation_->connected() && event_pub_.getNumSubscribers() > 0);
  }
  // motion: navigation: the robot stops (its goal is cancelled) and is driven no more.
  void halt() {
    std::lock_guard<std::mutex> lock(mutex_);
    halted_ = true;  // a state sent again later must not drive it again
    if (navigation_) navigation_->pursue(std::nullopt);
  }
  // What the robot's navigation says now; none with motion: simulated.
  std::optional<NavigationSample> navigation() {
    return navigation_ ? std::optional<NavigationSample>(navigation_->sample()) : std::nullopt;
  }

 private:
  void publishPose(const StateReport& state, const ros::Time& now);
  void drive(const StateReport& state);  // motion: navigation

  std::mutex mutex_;  // states go out from the tick callback and the negotiation worker
  const glocal::Mission& mission_;
  std::string robot_;
  tf2_ros::TransformBroadcaster tf_;
  ros::Publisher state_pub_, route_pub_;
  glocal::Vec2 last_{};
  bool moved_once_ = false;
  double yaw_ = 0.0;                              // [rad], the direction of the last move
  std::unique_ptr<NavigationClient> navigation_;  // motion: navigation only
  bool halted_ = false;                           // the agent is out of the mission
  ros::Publisher event_pub_;                      // navigation_events
};

}  // namespace glocal_agent
