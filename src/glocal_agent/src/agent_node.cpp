#include "glocal_agent/agent_node.h"

#include <glocal_msgs/AssignTask.h>
#include <glocal_msgs/Departures.h>
#include <glocal_msgs/Heartbeat.h>
#include <glocal_msgs/LockPlanner.h>
#include <glocal_msgs/LockTask.h>
#include <glocal_msgs/MissionResult.h>
#include <glocal_msgs/TaskAllocation.h>
#include <glocal_msgs/Tick.h>
#include <glocal_msgs/TickReport.h>
#include <glocal_msgs/WillingnessReply.h>

#include "glocal_agent/agent_messages.h"
#include "glocal_ros/conversions.h"
#include "glocal_ros/params.h"

namespace glocal_agent {

AgentNode::AgentNode(ros::NodeHandle& nh, ros::NodeHandle& nh_private, std::shared_ptr<const glocal::Mission> loaded,
                     std::shared_ptr<glocal_ros::SharedTimers> timers, std::shared_ptr<WorldUpdateCache> updates)
    : nh_(nh),
      mission_owner_(loaded ? std::move(loaded) : std::make_shared<glocal::Mission>(glocal_ros::loadMissionParam(nh))),
      mission_(*mission_owner_),
      timers_(timers ? std::move(timers) : std::make_shared<glocal_ros::SharedTimers>(nh)),
      updates_(updates ? std::move(updates) : std::make_shared<WorldUpdateCache>()) {
  params_ = loadAgentNodeParams(nh, nh_private, mission_);
  self_ = mission_.agentIndex(params_.agent);
  loss_ = std::make_unique<glocal::MessageLoss>(params_.run.message_loss, params_.seed,
                                                static_cast<std::uint64_t>(self_ + 1));
  session_ = std::make_unique<AgentSession>(mission_, self_, params_.run, static_cast<AgentSessionPort&>(*this),
                                            loss_->enabled(), params_.lookahead);
  advertise();
  watchLiveness();
  if (loss_->enabled()) {
    // Lossy links (docs/faults.md): this agent's state goes again until the world state of its
    // tick shows the environment has it (help requests: NegotiatorConfig::of).
    resend_timer_ = timers_->every(params_.run.resend_s, nh_.getCallbackQueue(), [this] {
      if (const auto unconfirmed = session_->unconfirmedState()) publishState(*unconfirmed);
    });
  }
  negotiator_ = std::make_unique<Negotiator>(NegotiatorConfig::of(params_.run, params_.agent, self_, params_.seed),
                                             static_cast<NegotiationPort&>(*this));
  worker_ = std::make_unique<glocal::WorkQueue<NegotiationJob>>([this](NegotiationJob& job) { runNegotiation(job); });
  readiness_ = std::make_unique<glocal_ros::Readiness>(params_.agent);
  ready_timer_ = timers_->every(0.05, nh_.getCallbackQueue(), [this] { checkReady(); });
}

void AgentNode::advertise() {
  outputs_ = std::make_unique<RobotOutputs>(nh_, mission_, params_.agent, params_.run);  // agent_state, tf, route
  // Sized for the team: nodelets share one publication per topic, with the first advertiser's queue.
  report_pub_ = nh_.advertise<glocal_msgs::TickReport>("tick_report", 8 * mission_.agents.size(), /*latch=*/true);
  // Requests and replies go through the relay (glocal_environment/relay_node.h): four links per
  // agent instead of 2 n, and only the replies to its own requests reach an agent.
  help_pub_ = nh_.advertise<glocal_msgs::HelpRequest>("to_relay/help_request", 64 * mission_.agents.size());
  reply_pub_ = nh_.advertise<glocal_msgs::WillingnessReply>("to_relay/willingness_reply", 64 * mission_.agents.size());
  allocation_pub_ = nh_.advertise<glocal_msgs::TaskAllocation>("task_allocation", 64 * mission_.agents.size());
  link_watch_ = std::make_unique<glocal_ros::LinkWatch>(nh_, params_.run.relink_check_s, params_.agent);
  link_watch_->subscribe(tick_sub_, nh_, "tick", 4, &AgentNode::onTick, this);
  // world_update, not world_state
  world_ = std::make_unique<WorldFollower>(nh_, mission_, params_.agent, *timers_, updates_);
  link_watch_->subscribe(world_sub_, nh_, "world_update", 16, &AgentNode::onWorld, this);
  link_watch_->subscribe(plan_sub_, nh_, "plan", 4, &AgentNode::onPlan, this, [this] { return plan_seen_; });
  link_watch_->subscribe(help_sub_, nh_, "help_request", 256, &AgentNode::onHelpRequest, this);
  link_watch_->subscribe(reply_sub_, nh_, params_.agent + "/willingness_reply", 1024, &AgentNode::onReply, this);
  notify_srv_ = nh_.advertiseService(params_.agent + "/notify_failure", &AgentNode::onNotifyFailure, this);
  // Before tick 0 only: the environment lists the peers that died (latched `departures`); their
  // services will never all be up, so readiness must not wait for them.
  link_watch_->subscribe(gone_sub_, nh_, "departures", 4, &AgentNode::onDepartures, this);
  assign_srv_ = nh_.advertiseService(params_.agent + "/assign_task", &AgentNode::onAssignTask, this);
  // The mission is over: end now, while the environment ends, rather than when roslaunch stops
  // the agents ten at a time (0.6 s of a 10-agent launch's end, docs/design.md §13).
  result_sub_ = nh_.subscribe("mission_result", 1, &AgentNode::onResult, this);
}

// Liveness (docs/faults.md): heartbeats from the main spinner, so a hung process goes silent;
// and a link from the environment, which it sees drop when this process dies.
void AgentNode::watchLiveness() {
  heartbeat_pub_ = nh_.advertise<glocal_msgs::Heartbeat>("heartbeat", mission_.agents.size() * 2);
  link_watch_->watch(liveness_sub_, [this] {
    return nh_.subscribe(params_.agent + "/liveness", 1, +[](const glocal_msgs::Heartbeat&) {});
  });
  heartbeat_timer_ = timers_->every(params_.run.heartbeat_period_s, nh_.getCallbackQueue(), [this] {
    heartbeat_pub_.publish(glocal_ros::heartbeat(params_.agent, heartbeat_seq_++));
  });
}

AgentNode::~AgentNode() {
  worker_->requestStop();
  plan_watch_.stop();  // unblocks a running negotiation or re-plan follow-up
  negotiator_->replies().stop();
  worker_->stop();
}

// Every link of the protocol must be connected before the clock may start, or the first
// messages would be lost. Counts include this node's own (intra-process) links.
void AgentNode::checkReady() {
  if (ready_) return;
  glocal_ros::Readiness& r = *readiness_;
  r.begin();
  r.need(plan_seen_, "initial plan");
  r.need(tick_sub_.getNumPublishers() > 0, "tick publisher");
  r.need(world_sub_.getNumPublishers() > 0, "world_update publisher");
  r.need(world_->resyncSubscribers() > 0, "world_resync subscriber");
  r.need(outputs_->stateSubscribers() > 0, "agent_state subscriber");
  r.need(outputs_->navigationReady(), "move_base action server and navigation_events subscriber");
  r.need(report_pub_.getNumSubscribers() > 0, "tick_report subscriber");
  // The relay's four links: it hears this agent's requests and replies, and sends it every
  // request and the replies to its own.
  r.need(help_pub_.getNumSubscribers() > 0, "relay of help_request");
  r.need(reply_pub_.getNumSubscribers() > 0, "relay of willingness_reply");
  r.need(help_sub_.getNumPublishers() > 0, "help_request from the relay");
  r.need(reply_sub_.getNumPublishers() > 0, "willingness_reply from the relay");
  r.need(gone_sub_.getNumPublishers() > 0, "departures publisher");
  r.need(liveness_sub_.getNumPublishers() > 0, "liveness link");
  // Not the peers reported gone, nor those in this process (agent_messages.h).
  r.needServices(nh_, readinessServices(mission_, params_.agent, gone_, senders_.agentsShareAProcess()));
  if (!r.done()) return;
  // Persistent clients only now: one made before its server exists stays invalid for good.
  lock_task_ = nh_.serviceClient<glocal_msgs::LockTask>("lock_task", /*persistent=*/true);
  lock_planner_ = nh_.serviceClient<glocal_msgs::LockPlanner>("lock_planner", true);
  // assign_task and request_replan get a fresh, time-bounded connection per call
  // (glocal_ros/service_call.h): their servers may die, hang or respawn.
  ready_ = true;
  ready_timer_.stop();
  link_watch_->stop();  // every link is up; a subscription made anew now could miss a message
  gone_sub_.shutdown();  // from tick 0 on, a death is a failure the world state reports
  report_pub_.publish(glocal_ros::tickReport(params_.agent, 0, glocal_msgs::TickReport::READY));
}

void AgentNode::report(std::uint32_t tick, bool leaving) {
  report_pub_.publish(glocal_ros::tickReport(
      params_.agent, tick, leaving ? glocal_msgs::TickReport::LEAVING : glocal_msgs::TickReport::UPDATE));
  if (leaving) ROS_WARN("%s: broken at tick %u, leaving the mission", params_.agent.c_str(), tick);
}

void AgentNode::publishState(const StateReport& state) { outputs_->publish(state); }

void AgentNode::negotiate(NegotiationJob job) { worker_->push(std::move(job)); }

bool AgentNode::from(const std::string& caller, const std::string& node, const char* what, bool agent) {
  if (agent ? senders_.isAgent(caller, node) : senders_.is(caller, node)) return true;
  GLOCAL_REFUSED("%s: refused %s from %s (only %s sends it)", params_.agent.c_str(), what, caller.c_str(),
                 node.c_str());
  return false;
}

void AgentNode::onTick(const ros::MessageEvent<const glocal_msgs::Tick>& event) {
  if (!from(event.getPublisherName(), "clock", "a tick")) return;
  world_->awaiting(event.getMessage()->tick);  // world state tick - 1 is asked for again if it does not come
  session_->tick(event.getMessage()->tick);
}

void AgentNode::onPlan(const ros::MessageEvent<const glocal_msgs::Plan>& event) {
  if (!from(event.getPublisherName(), "planner", "a plan")) return;
  const glocal_msgs::Plan& msg = *event.getMessage();
  try {
    session_->plan(planFromMsg(mission_, self_, msg));
  } catch (const std::exception& e) {
    ROS_ERROR("%s: ignoring plan %lu: %s", params_.agent.c_str(), static_cast<unsigned long>(msg.plan_id), e.what());
    return;
  }
  plan_watch_.planSeen(msg.plan_id, msg.requested_tick);
  plan_seen_ = true;
}

void AgentNode::onWorld(const ros::MessageEvent<const glocal_msgs::WorldUpdate>& event) {
  if (!from(event.getPublisherName(), "environment", "a world update")) return;
  const glocal_msgs::WorldUpdate::ConstPtr& msg = event.getMessage();
  if (session_->left() || loss_->drop()) return;
  try {  // one sent again (message loss) or older than the world held is not taken
    if (const WorldView* world = world_->take(msg)) session_->world(*world);
  } catch (const std::exception& e) {
    GLOCAL_REFUSED("%s: ignoring world update %u: %s", params_.agent.c_str(), msg->tick, e.what());
  }
}

void AgentNode::onDepartures(const ros::MessageEvent<const glocal_msgs::Departures>& event) {
  if (!from(event.getPublisherName(), "environment", "departures")) return;
  for (const auto& name : event.getMessage()->agents) {
    if (!ready_ && name != params_.agent && mission_.agentIndex(name) >= 0) gone_.insert(name);
  }
}

void AgentNode::onResult(const ros::MessageEvent<const glocal_msgs::MissionResult>& event) {
  // The mission is over: end now, while the environment ends, rather than when roslaunch stops
  // the agents ten at a time (0.6 s of a 10-agent launch's end, docs/design.md §13).
  if (from(event.getPublisherName(), "environment", "the mission result")) ros::shutdown();
}

bool AgentNode::onNotifyFailure(
    ros::ServiceEvent<glocal_msgs::NotifyFailure::Request, glocal_msgs::NotifyFailure::Response>& event) {
  auto& res = event.getResponse();
  res.ack = false;
  if (!from(event.getCallerName(), "environment", "notify_failure")) return true;
  std::string error;
  const std::optional<Notice> notice = noticeFromRequest(mission_, event.getRequest(), error);
  if (!notice) ROS_ERROR("%s: %s", params_.agent.c_str(), error.c_str());
  res.ack = notice && session_->notice(*notice);
  return true;
}

bool AgentNode::onAssignTask(
    ros::ServiceEvent<glocal_msgs::AssignTask::Request, glocal_msgs::AssignTask::Response>& event) {
  const auto& req = event.getRequest();
  auto& res = event.getResponse();
  res.accepted = false;
  if (mission_.agentIndex(req.negotiator) < 0 ||
      !from(event.getCallerName(), req.negotiator, "assign_task", /*agent=*/true))
    return true;
  res.accepted = session_->award(mission_.taskIndex(req.task));
  return true;
}

void AgentNode::onHelpRequest(const ros::MessageEvent<const glocal_msgs::HelpRequest>& event) {
  if (!from(event.getPublisherName(), "relay", "a help request")) return;
  const glocal_msgs::HelpRequest& request = *event.getMessage();
  if (request.requester == params_.agent || session_->left() || loss_->drop()) return;
  const std::optional<int> task = helpTask(mission_, request);
  if (!task) {
    GLOCAL_REFUSED("%s: refused a help request of '%s' for '%s'", params_.agent.c_str(), request.requester.c_str(),
                   request.task.c_str());
    return;
  }
  if (const std::optional<Reply> reply = session_->replyTo(*task))
    reply_pub_.publish(replyMsg(request, params_.agent, *reply));
}

void AgentNode::onReply(const ros::MessageEvent<const glocal_msgs::WillingnessReply>& event) {
  if (!from(event.getPublisherName(), "relay", "a willingness reply")) return;
  const glocal_msgs::WillingnessReply& msg = *event.getMessage();
  if (msg.requester != params_.agent || loss_->drop()) return;
  const std::optional<Reply> reply = replyFromMsg(mission_, params_.agent, msg);
  if (!reply) {
    GLOCAL_REFUSED("%s: refused a reply of '%s' (willingness %g, utility %g)", params_.agent.c_str(),
                   msg.responder.c_str(), msg.willingness, msg.utility);
    return;
  }
  negotiator_->replies().add(msg.request_id, *reply);
}

}  // namespace glocal_agent
