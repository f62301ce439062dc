#pragma once
// ROS wrapper of one agent: translates ticks, world states, plans, help requests and failure
// notices into AgentCore calls, and runs the Negotiator (the protocol, ROS-free) on a worker
// thread so that the single-threaded spinner that delivers replies is never blocked. The node
// is the negotiator's NegotiationPort: locks, assignments and re-plans are service calls, help
// requests and allocations are messages.
#include <glocal_msgs/AgentState.h>
#include <glocal_msgs/AssignTask.h>
#include <glocal_msgs/Departures.h>
#include <glocal_msgs/HelpRequest.h>
#include <glocal_msgs/MissionResult.h>
#include <glocal_msgs/NotifyFailure.h>
#include <glocal_msgs/Plan.h>
#include <glocal_msgs/Tick.h>
#include <glocal_msgs/WillingnessReply.h>
#include <glocal_msgs/WorldState.h>
#include <ros/ros.h>

#include <condition_variable>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <thread>

#include "glocal_agent/agent_core.h"
#include "glocal_agent/negotiator.h"
#include "glocal_agent/plan_watch.h"
#include "glocal_agent/repair_strategy.h"
#include "glocal_agent/willingness.h"
#include "glocal_core/message_loss.h"
#include "glocal_core/mission.h"
#include "glocal_core/replan_retry.h"
#include "glocal_ros/link_watch.h"
#include "glocal_ros/master_state.h"
#include "glocal_ros/wall_throttle.h"

namespace glocal_agent {

struct AgentParams {
  std::string agent;         // mission agent this node is
  glocal::RunConfig run;     // every run and agent/ parameter, validated (the one copy)
  double disposition = 0.0;  // w_i(t) of this agent, in [-1, 1]
  std::uint64_t seed = 1;    // run seed (message loss draws, the first-replies model)
};

class AgentNode : private NegotiationPort, private glocal::ReplanPort {
 public:
  AgentNode(ros::NodeHandle& nh, ros::NodeHandle& nh_private);
  ~AgentNode();

 private:
  void loadParams(ros::NodeHandle& nh, ros::NodeHandle& nh_private);
  void onTick(const glocal_msgs::Tick& tick);
  void runTick(std::uint32_t tick);
  void onWorld(const glocal_msgs::WorldState& world);
  void onPlan(const glocal_msgs::Plan& plan);
  void onHelpRequest(const glocal_msgs::HelpRequest& request);
  void onReply(const glocal_msgs::WillingnessReply& reply);
  bool onNotifyFailure(glocal_msgs::NotifyFailure::Request& req, glocal_msgs::NotifyFailure::Response& res);
  bool onAssignTask(glocal_msgs::AssignTask::Request& req, glocal_msgs::AssignTask::Response& res);
  void checkReady(const ros::WallTimerEvent&);
  void publishState(std::uint32_t tick);
  void report(std::uint32_t tick, std::uint8_t kind);

  void workerLoop();

  // NegotiationPort (called on the worker thread).
  LockAnswer lockTask(int task) override;
  LockAnswer lockPlanner() override;
  std::size_t expectedReplies() override;
  Reply ownReply(int task) override;
  void publishHelpRequest(int task, std::uint64_t request_id, std::uint32_t tick) override;
  bool assignTask(const std::string& winner, int task, std::uint64_t request_id, std::uint32_t tick) override;
  void awardSelf(int task) override;
  void publishAllocation(int task, std::uint64_t request_id, std::uint32_t tick,
                         const std::optional<Reply>& winner) override;
  bool requestReplan(std::uint32_t tick) override;
  void negotiationStarted() override;
  void negotiationEnded() override;
  RepairDecision decideRepair(const NegotiationJob& job) override;
  // glocal::ReplanPort (worker thread): following up a re-plan this agent asked for.
  bool awaitPlan(std::uint32_t tick, double timeout_s) override;
  bool pause(double seconds) override;
  void releasePlanner();

  ros::NodeHandle nh_;
  AgentParams params_;
  glocal::Mission mission_;
  int self_ = -1;
  std::unique_ptr<AgentCore> core_;
  std::mutex core_mutex_;  // core_ is used by the spinner and the worker

  ros::Publisher state_pub_, report_pub_, help_pub_, reply_pub_, allocation_pub_;
  ros::Subscriber tick_sub_, world_sub_, plan_sub_, help_sub_, reply_sub_;
  ros::ServiceServer notify_srv_, assign_srv_;
  ros::ServiceClient lock_task_, lock_planner_;  // the environment's: it outlives the agents
  ros::WallTimer ready_timer_, heartbeat_timer_, resend_timer_;
  std::unique_ptr<glocal::MessageLoss> loss_;
  std::optional<glocal_msgs::AgentState> last_state_;  // re-sent until its tick's world state comes
  long long last_world_tick_ = -1;                     // latest world state taken (main spinner)
  ros::Publisher heartbeat_pub_;
  ros::Subscriber liveness_sub_;  // the environment sees this link drop when the process dies
  glocal_ros::ServiceCensus services_;  // readiness: the services the master lists
  glocal_ros::WallThrottle wait_log_{10.0};  // "not ready yet" lines before tick 0
  ros::Subscriber gone_sub_;      // departures: peers the environment reported gone before tick 0
  ros::Subscriber result_sub_;    // mission_result: the mission is over, this node ends
  // Until ready: subscriptions a failed negotiation left short are made anew (after the subscribers).
  std::unique_ptr<glocal_ros::LinkWatch> link_watch_;
  std::set<std::string> gone_;    // main spinner only
  std::uint64_t heartbeat_seq_ = 0;
  bool ready_ = false;
  bool plan_seen_ = false;  // set by onPlan, read by checkReady and the link watch (all on the main spinner)

  std::optional<std::uint32_t> waiting_tick_;  // a tick deferred until its plan arrives
  // A tick that came before the world state of the tick before it (the clock's tick and the
  // environment's world state travel on different links): run when that world state is in.
  std::optional<std::uint32_t> early_tick_;
  std::optional<NegotiationJob> job_;          // negotiation queued by a failure notice
  // Tick of the last failure notice or allocation round told (main spinner): only in such a tick
  // does the clock wait for this agent's report (glocal_clock/tick_barrier.h).
  long long notified_tick_ = -1;
  bool left_ = false;

  // Worker thread and its hand-off.
  std::thread worker_;
  std::mutex job_mutex_;
  std::condition_variable job_cv_;
  std::deque<NegotiationJob> jobs_;
  bool stopping_ = false;  // guarded by job_mutex_
  PlanWatch plan_watch_;  // plans seen, for the re-plan follow-up (spinner and worker)
  std::unique_ptr<Negotiator> negotiator_;
  std::unique_ptr<RepairStrategy> strategy_;  // glocal, adaptive: repair locally or call the planner
  std::vector<double> dispositions_;          // every agent's w_i(t), for the strategy's forecast
};

}  // namespace glocal_agent
