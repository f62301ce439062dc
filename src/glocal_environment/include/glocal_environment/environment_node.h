#pragma once
// ROS wrapper of the environment: translates agent states, plans and lock calls into Referee
// calls (the rules, ROS-free), publishes the world state each tick, tells the agents of a
// failure one by one, and ends the mission with the result. The failure notices (blocking service
// calls) and the world-state broadcast that follows them run on a notifier thread, and the stall
// watchdog on a callback queue and thread of its own: an agent that hangs while being told of a
// failure blocks neither the node's callbacks (lock services, states) nor the watchdog.
//
// Real faults (docs/faults.md are detected on the watchdog's thread too: every agent
// subscribes to `<agent>/liveness`, which this node publishes ten times a second, so the link
// drops when the agent's process dies (crash); every agent sends `heartbeat` from its main
// spinner, so one silent for agent_timeout_s has hung. Either way the referee declares it
// failed, the clock is told it left, and the failure is repaired like an injected one.
#include <glocal_msgs/AgentState.h>
#include <glocal_msgs/Departures.h>
#include <glocal_msgs/Heartbeat.h>
#include <glocal_msgs/LockPlanner.h>
#include <glocal_msgs/LockTask.h>
#include <glocal_msgs/Plan.h>
#include <glocal_msgs/WorldState.h>
#include <ros/ros.h>

#include <atomic>
#include <mutex>
#include <thread>

#include <memory>
#include <optional>

#include "glocal_core/message_loss.h"
#include "glocal_core/mission.h"
#include "glocal_core/replan_retry.h"
#include "glocal_core/run_config.h"
#include "glocal_core/work_queue.h"
#include "glocal_environment/environment_node_events.h"
#include "glocal_environment/environment_node_journal.h"
#include "glocal_environment/environment_node_notices.h"
#include "glocal_environment/environment_node_params.h"
#include "glocal_environment/environment_node_world.h"
#include "glocal_environment/environment_session.h"
#include "glocal_environment/liveness_monitor.h"
#include "glocal_environment/orphaned_replan.h"
#include "glocal_ros/link_watch.h"
#include "glocal_ros/own_queue.h"
#include "glocal_ros/readiness.h"
#include "glocal_ros/repeating_publisher.h"
#include "glocal_ros/senders.h"

namespace glocal_environment {

// A latched publisher on `topic` that has published `first` (departures, the map).
template <typename Message>
ros::Publisher advertiseLatched(ros::NodeHandle& nh, const std::string& topic, const Message& first) {
  ros::Publisher pub = nh.advertise<Message>(topic, 1, /*latch=*/true);
  pub.publish(first);
  return pub;
}
// The mission's grid map latched on `map` (environment_node_map.cpp); none without a map.
ros::Publisher advertiseMap(ros::NodeHandle& nh, const glocal::Mission& mission);
// The result file at `path` (none when empty); false, logged FATAL, when it cannot be written.
bool writeResultFile(const std::string& path, const std::string& yaml);

// Its name as a reporter in tick_report and as a re-plan requester.
constexpr const char* kEnvironment = "environment";

// Exit code of a mission that had to stop before every task was done (result `aborted`).
constexpr int kAbortedExit = 4;
// Exit code of an environment shut down (roslaunch, a signal) before the mission ended.
constexpr int kShutDownExit = 5;

class EnvironmentNode {
 public:
  EnvironmentNode(ros::NodeHandle& nh, ros::NodeHandle& nh_private);
  ~EnvironmentNode();
  int exitCode() const { return exit_code_; }
  // SIGINT/SIGTERM (roslaunch ending the launch, Ctrl-C) are handled here, not by roscpp: a
  // mission not yet ended is recorded with the cause — a required node that died, or the signal.
  void onSignal() { onShutdown(); }
  // After the spinner stopped: a mission not yet ended is recorded as shut down before the end.
  void onShutdown();

 private:
  void advertise();
  void startWatchdog();
  // Inputs, each taken only from the node it is about (glocal_ros/senders.h).
  bool fromAgent(const std::string& caller, const std::string& agent, const char* what);
  void onAgentState(const ros::MessageEvent<const glocal_msgs::AgentState>& event);
  void onPlan(const ros::MessageEvent<const glocal_msgs::Plan>& event);
  bool onLockTask(ros::ServiceEvent<glocal_msgs::LockTask::Request, glocal_msgs::LockTask::Response>& event);
  bool onLockPlanner(ros::ServiceEvent<glocal_msgs::LockPlanner::Request, glocal_msgs::LockPlanner::Response>& event);
  void checkReady(const ros::WallTimerEvent&);
  // Before tick 0: this node's READY (once ready) and every LEAVING it sent, again.
  void repeatPrestartReports(const ros::WallTimerEvent&);
  // One barrier report on tick_report (READY, UPDATE, or LEAVING on a failed agent's behalf);
  // an UPDATE names the agents whose reports the tick still needs (TickBarrier). Then the
  // barrier's state on tick_state.
  void publishReport(const std::string& reporter, std::uint32_t tick, std::uint8_t kind,
                     const std::vector<std::string>& awaited = {});
  void watchdog(const ros::WallTimerEvent&);
  void onHeartbeat(const ros::MessageEvent<const glocal_msgs::Heartbeat>& event);  // watchdog thread
  void checkLiveness(const ros::WallTimerEvent&);
  void declareFailed(int agent, FailureCause cause, const std::string& why);
  bool requestOrphanedReplan(std::uint32_t tick);
  void tryProcess();
  void handleClosed(TickOutcome out);  // a closed tick: to announce, or the end
  // A respawn after tick 0, once every live node is linked again: the last closed tick is
  // announced again (docs/faults.md, "The environment respawns"), then ticks close again.
  void resume();
  void announce(const TickOutcome& out);
  void publishWorld(std::uint32_t tick);
  void finish();
  double elapsed_s() const;  // wall time since the node started
  void record(const MissionResult& result);
  // Why the launch is ending: the infrastructure nodes the master no longer lists, if any.
  std::string shutdownCause();

  ros::NodeHandle nh_;
  glocal_ros::Senders senders_{nh_};
  // The stall watchdog and liveness (before what is made on it).
  glocal_ros::OwnQueue watchdog_queue_;
  EnvironmentParams params_;
  glocal::Mission mission_;
  std::unique_ptr<EnvironmentSession> session_;  // the rules and their state (thread-safe)
  std::unique_ptr<EnvironmentJournal> journal_;  // with params_.respawn: the run's journal
  std::atomic<bool> holding_{false};             // a respawn: no tick closes before resume()
  std::unique_ptr<LivenessMonitor> liveness_;    // crashes and hangs (thread-safe)

  ros::Publisher report_pub_, result_pub_;
  std::unique_ptr<NoticeSender> notices_;  // a closed tick's failure notices (notifier thread)
  ros::Publisher tick_state_pub_;  // latched: the clock's barrier as this node left it
  std::mutex report_mutex_;
  std::unique_ptr<WorldBroadcast> world_;          // world_state, world_update (environment_node_world.h)
  glocal_ros::Readiness readiness_{kEnvironment};  // before tick 0: what it waits for
  ros::Publisher map_pub_;                         // latched: the mission's grid map (only with one)
  ros::Publisher departures_pub_;  // latched: agents gone before tick 0 (the others do not wait for them)
  ros::Subscriber state_sub_, plan_sub_;
  std::unique_ptr<AgentEventListener> agent_events_;  // wall time: rounds' ends, navigation events
  ros::ServiceServer lock_task_srv_, lock_planner_srv_;
  ros::WallTimer ready_timer_, watchdog_timer_, shutdown_timer_, liveness_timer_;
  ros::Subscriber heartbeat_sub_;              // on the watchdog queue
  std::unique_ptr<glocal_ros::LinkWatch> link_watch_;  // until ready (after the subscribers)
  std::unique_ptr<glocal::MessageLoss> loss_;          // agent_state messages dropped on receipt
  std::vector<ros::Publisher> liveness_pub_;           // by mission agent index
  std::unique_ptr<OrphanedReplanFollower> replan_follower_;  // a re-plan whose requester died
  // Before tick 0 the environment's READY and every LEAVING it sent go out again each
  // relink_check_s: a latched publisher keeps only its last message, and a subscription made
  // anew (glocal_ros/link_watch.h) must get them all.
  ros::WallTimer prestart_timer_;
  std::atomic<bool> waiting_for_planner_only_{false};
  double started_s_ = 0.0;  // the launch's first environment's start [wall s since the epoch]
  // Closed ticks announced in order (failure notices, world state, tick report) on its thread.
  std::unique_ptr<glocal::WorkQueue<TickOutcome>> notifier_;
  std::atomic<int> exit_code_{0};
};

}  // namespace glocal_environment
