#pragma once
// ROS wrapper of one agent: translates ticks, world states, plans, help requests and failure
// notices into AgentCore calls, and runs the Negotiator (the protocol, ROS-free) on a worker
// thread so that the single-threaded spinner that delivers replies is never blocked. The node
// is the negotiator's NegotiationPort: locks, assignments and re-plans are service calls, help
// requests and allocations are messages.
#include <glocal_msgs/AssignTask.h>
#include <glocal_msgs/Departures.h>
#include <glocal_msgs/HelpRequest.h>
#include <glocal_msgs/MissionResult.h>
#include <glocal_msgs/NotifyFailure.h>
#include <glocal_msgs/Plan.h>
#include <glocal_msgs/Tick.h>
#include <glocal_msgs/WillingnessReply.h>
#include <glocal_msgs/WorldUpdate.h>
#include <ros/ros.h>

#include <memory>
#include <mutex>
#include <optional>
#include <set>

#include "glocal_agent/agent_core.h"
#include "glocal_agent/agent_node_outputs.h"
#include "glocal_agent/agent_node_params.h"
#include "glocal_agent/agent_node_world.h"
#include "glocal_agent/agent_session.h"
#include "glocal_agent/negotiation_log.h"
#include "glocal_agent/negotiator.h"
#include "glocal_agent/plan_watch.h"
#include "glocal_core/message_loss.h"
#include "glocal_core/mission.h"
#include "glocal_core/replan_retry.h"
#include "glocal_core/work_queue.h"
#include "glocal_ros/link_watch.h"
#include "glocal_ros/readiness.h"
#include "glocal_ros/senders.h"
#include "glocal_ros/shared_timers.h"

namespace glocal_agent {

class AgentNode : private NegotiationPort, private glocal::ReplanPort, private AgentSessionPort {
 public:
  // `loaded`: the run's mission, read already (agents_node reads it once for all its agents:
  // parsing 10,000 tasks a thousand times took most of a 1000-agent start-up); null: read here.
  // `timers`: the process's shared timers (agents_node's, for all its agents); null: its own.
  // `updates`: the process's world update decoder (agent_node_update_cache.h), on `loaded`; null: its own.
  AgentNode(ros::NodeHandle& nh, ros::NodeHandle& nh_private, std::shared_ptr<const glocal::Mission> loaded = nullptr,
            std::shared_ptr<glocal_ros::SharedTimers> timers = nullptr,
            std::shared_ptr<WorldUpdateCache> updates = nullptr);
  ~AgentNode();

 private:
  void advertise();
  void watchLiveness();
  // Inputs, each taken only from the node that sends it (glocal_ros/senders.h): ticks from the
  // clock; world states, departures, the result and notices from the environment; plans from the
  // planner; help requests and replies from the relay (which checks who wrote them); awards
  // from the negotiating agent.
  // `agent`: `node` is a mission agent's name, whose node Senders::isAgent knows (its own, or
  // the agents' nodelet process and nothing else).
  bool from(const std::string& caller, const std::string& node, const char* what, bool agent = false);
  void onTick(const ros::MessageEvent<const glocal_msgs::Tick>& event);
  void onWorld(const ros::MessageEvent<const glocal_msgs::WorldUpdate>& event);
  void onPlan(const ros::MessageEvent<const glocal_msgs::Plan>& event);
  void onDepartures(const ros::MessageEvent<const glocal_msgs::Departures>& event);
  void onResult(const ros::MessageEvent<const glocal_msgs::MissionResult>& event);
  void onHelpRequest(const ros::MessageEvent<const glocal_msgs::HelpRequest>& event);
  void onReply(const ros::MessageEvent<const glocal_msgs::WillingnessReply>& event);
  bool onNotifyFailure(
      ros::ServiceEvent<glocal_msgs::NotifyFailure::Request, glocal_msgs::NotifyFailure::Response>& event);
  bool onAssignTask(ros::ServiceEvent<glocal_msgs::AssignTask::Request, glocal_msgs::AssignTask::Response>& event);
  void checkReady();

  void runNegotiation(const NegotiationJob& job);
  void log(const std::vector<LogLine>& lines);

  // AgentSessionPort (the main spinner).
  void publishState(const StateReport& state) override;
  void report(std::uint32_t tick, bool leaving) override;
  void negotiate(NegotiationJob job) override;
  std::optional<NavigationSample> navigation() override { return outputs_->navigation(); }
  void halt() override { outputs_->halt(); }
  // NegotiationPort (called on the worker thread).
  LockAnswer lockTask(int task) override;
  LockAnswer lockPlanner() override;
  std::size_t expectedReplies() override { return session_->expectedReplies(); }
  Reply ownReply(int task) override { return session_->ownReply(task); }
  void publishHelpRequest(int task, std::uint64_t request_id, std::uint32_t tick) override;
  bool assignTask(const std::string& winner, int task, std::uint64_t request_id, std::uint32_t tick) override;
  void awardSelf(int task) override { session_->awardSelf(task); }
  void publishAllocation(int task, std::uint64_t request_id, std::uint32_t tick,
                         const std::optional<Reply>& winner) override;
  bool requestReplan(std::uint32_t tick) override;
  void negotiationStarted() override { session_->negotiationStarted(); }
  void negotiationEnded() override { session_->negotiationEnded(); }
  RepairDecision decideRepair(const NegotiationJob& job) override { return session_->decideRepair(job); }
  // glocal::ReplanPort (worker thread): following up a re-plan this agent asked for.
  bool awaitPlan(std::uint32_t tick, double timeout_s) override;
  bool pause(double seconds) override { return plan_watch_.pause(seconds); }
  void releasePlanner();

  ros::NodeHandle nh_;
  glocal_ros::Senders senders_{nh_};
  AgentParams params_;
  std::shared_ptr<const glocal::Mission> mission_owner_;  // agents_node's one copy, or this node's
  const glocal::Mission& mission_;
  int self_ = -1;
  std::unique_ptr<AgentSession> session_;  // the rules' sequencing and the core

  ros::Publisher report_pub_, help_pub_, reply_pub_, allocation_pub_;
  ros::Subscriber tick_sub_, world_sub_, plan_sub_, help_sub_, reply_sub_;
  ros::ServiceServer notify_srv_, assign_srv_;
  ros::ServiceClient lock_task_, lock_planner_;  // the environment's: it outlives the agents
  std::unique_ptr<glocal::MessageLoss> loss_;
  ros::Publisher heartbeat_pub_;
  ros::Subscriber liveness_sub_;  // the environment sees this link drop when the process dies
  std::unique_ptr<WorldFollower> world_;              // world_update applied (agent_node_world.h)
  std::unique_ptr<RobotOutputs> outputs_;             // tf and nav_msgs/Path (agent_node_outputs.h)
  std::unique_ptr<glocal_ros::Readiness> readiness_;  // before tick 0: what it waits for
  ros::Subscriber gone_sub_;      // departures: peers the environment reported gone before tick 0
  ros::Subscriber result_sub_;    // mission_result: the mission is over, this node ends
  // Until ready: subscriptions a failed negotiation left short are made anew (after the subscribers).
  std::unique_ptr<glocal_ros::LinkWatch> link_watch_;
  std::set<std::string> gone_;    // main spinner only
  std::uint64_t heartbeat_seq_ = 0;
  bool ready_ = false;
  bool plan_seen_ = false;  // set by onPlan, read by checkReady and the link watch (all on the main spinner)
  std::shared_ptr<glocal_ros::SharedTimers> timers_;  // one timer per period for the process
  std::shared_ptr<WorldUpdateCache> updates_;         // one decoding per world update for the process
  // After what their callbacks use: members go in reverse order, so these stop first.
  glocal_ros::SharedTimers::Timer ready_timer_, heartbeat_timer_, resend_timer_;

  PlanWatch plan_watch_;  // plans seen, for the re-plan follow-up (spinner and worker)
  std::unique_ptr<Negotiator> negotiator_;
  // Negotiations run on their own thread, so the single-threaded spinner that delivers replies
  // is never blocked (last member: it stops first).
  std::unique_ptr<glocal::WorkQueue<NegotiationJob>> worker_;
};

}  // namespace glocal_agent
