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
#include "glocal_ros/params.h"

namespace glocal_agent {

void AgentNode::loadParams(ros::NodeHandle& nh, ros::NodeHandle& nh_private) {
  using namespace glocal_ros;
  params_.agent = requireString(nh_private, "agent");
  glocal::RunConfig c = loadSystemParams(nh);
  // Shared by all agents (namespace agent/), so one overlay key retunes the whole team;
  // agent/willingness_by_agent/<name> sets w_i(t) of one agent.
  loadAgentParams(nh, c, mission_.agentNames());
  params_.run = c;
  params_.disposition = c.dispositionOf(params_.agent);
  params_.seed = requireSeed(nh);
}

AgentNode::AgentNode(ros::NodeHandle& nh, ros::NodeHandle& nh_private) : nh_(nh) {
  mission_ = glocal_ros::loadMissionParam(nh);
  loadParams(nh, nh_private);
  self_ = mission_.agentIndex(params_.agent);
  if (self_ < 0) glocal_ros::badParam(nh_private, "agent", params_.agent, "not an agent of mission '" + mission_.name + "'");
  loss_ = std::make_unique<glocal::MessageLoss>(params_.run.message_loss, params_.seed,
                                                static_cast<std::uint64_t>(self_ + 1));
  session_ = std::make_unique<AgentSession>(mission_, self_, params_.run, static_cast<AgentSessionPort&>(*this),
                                            loss_->enabled());
  advertise();
  watchLiveness();
  if (loss_->enabled()) {
    // Lossy links (docs/faults.md): this agent's state goes again until the world state of its
    // tick shows the environment has it (help requests: NegotiatorConfig::of).
    resend_timer_ = nh_.createWallTimer(ros::WallDuration(params_.run.resend_s), [this](const ros::WallTimerEvent&) {
      if (const auto unconfirmed = session_->unconfirmedState())
        state_pub_.publish(stateToMsg(mission_, params_.agent, *unconfirmed));
    });
  }
  negotiator_ = std::make_unique<Negotiator>(NegotiatorConfig::of(params_.run, params_.agent, self_, params_.seed),
                                             static_cast<NegotiationPort&>(*this));
  worker_ = std::make_unique<glocal::WorkQueue<NegotiationJob>>([this](NegotiationJob& job) { runNegotiation(job); });
  ready_timer_ = nh_.createWallTimer(ros::WallDuration(0.05), &AgentNode::checkReady, this);
}

void AgentNode::advertise() {
  const std::size_t n = mission_.agents.size();
  state_pub_ = nh_.advertise<glocal_msgs::AgentState>("agent_state", n * 2);
  report_pub_ = nh_.advertise<glocal_msgs::TickReport>("tick_report", 8, /*latch=*/true);
  // Requests and replies go through the relay (glocal_environment/relay_node.h): four links per
  // agent instead of 2 n, and only the replies to its own requests reach an agent.
  help_pub_ = nh_.advertise<glocal_msgs::HelpRequest>("to_relay/help_request", 64);
  reply_pub_ = nh_.advertise<glocal_msgs::WillingnessReply>("to_relay/willingness_reply", 64);
  allocation_pub_ = nh_.advertise<glocal_msgs::TaskAllocation>("task_allocation", 64);
  link_watch_ = std::make_unique<glocal_ros::LinkWatch>(nh_, params_.run.relink_check_s, params_.agent);
  const ros::TransportHints fast = ros::TransportHints().tcpNoDelay();
  link_watch_->watch(tick_sub_, [this, fast] {
    return nh_.subscribe<glocal_msgs::Tick>(
        "tick", 4, [this](const glocal_msgs::Tick::ConstPtr& t) { session_->tick(t->tick); }, ros::VoidConstPtr(),
        fast);
  });
  link_watch_->watch(world_sub_, [this, fast] { return nh_.subscribe("world_state", 4, &AgentNode::onWorld, this, fast); });
  link_watch_->watchLatched(
      plan_sub_, [this, fast] { return nh_.subscribe("plan", 4, &AgentNode::onPlan, this, fast); },
      [this] { return plan_seen_; });
  link_watch_->watch(help_sub_, [this, fast] {
    return nh_.subscribe("help_request", 256, &AgentNode::onHelpRequest, this, fast);
  });
  link_watch_->watch(reply_sub_, [this, fast] {
    return nh_.subscribe<glocal_msgs::WillingnessReply>(
        params_.agent + "/willingness_reply", 1024,
        [this](const glocal_msgs::WillingnessReply::ConstPtr& msg) {
          if (msg->requester != params_.agent || loss_->drop()) return;
          negotiator_->replies().add(msg->request_id, Reply{msg->responder, msg->willingness, msg->utility});
        },
        ros::VoidConstPtr(), fast);
  });
  notify_srv_ = nh_.advertiseService(params_.agent + "/notify_failure", &AgentNode::onNotifyFailure, this);
  // Before tick 0 only: the environment lists the peers that died (latched `departures`); their
  // services will never all be up, so readiness must not wait for them.
  link_watch_->watch(gone_sub_, [this] {
    return nh_.subscribe<glocal_msgs::Departures>("departures", 4, [this](const glocal_msgs::Departures::ConstPtr& d) {
      for (const auto& name : d->agents) {
        if (!ready_ && name != params_.agent) gone_.insert(name);
      }
    });
  });
  assign_srv_ = nh_.advertiseService<glocal_msgs::AssignTask::Request, glocal_msgs::AssignTask::Response>(
      params_.agent + "/assign_task", [this](auto& req, auto& res) {
        res.accepted = session_->award(mission_.taskIndex(req.task));
        return true;
      });
  // The mission is over: end now, while the environment ends, rather than when roslaunch stops
  // the agents ten at a time (0.6 s of a 10-agent launch's end, docs/design.md §13).
  const boost::function<void(const glocal_msgs::MissionResult::ConstPtr&)> end = [](const auto&) { ros::shutdown(); };
  result_sub_ = nh_.subscribe<glocal_msgs::MissionResult>("mission_result", 1, end);
}

// Liveness (docs/faults.md): heartbeats from the main spinner, so a hung process goes silent;
// and a link from the environment, which it sees drop when this process dies.
void AgentNode::watchLiveness() {
  heartbeat_pub_ = nh_.advertise<glocal_msgs::Heartbeat>("heartbeat", mission_.agents.size() * 2);
  link_watch_->watch(liveness_sub_, [this] {
    return nh_.subscribe(params_.agent + "/liveness", 1, +[](const glocal_msgs::Heartbeat&) {});
  });
  heartbeat_timer_ =
      nh_.createWallTimer(ros::WallDuration(params_.run.heartbeat_period_s), [this](const ros::WallTimerEvent&) {
        glocal_msgs::Heartbeat beat;
        beat.agent = params_.agent;
        beat.seq = heartbeat_seq_++;
        heartbeat_pub_.publish(beat);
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
void AgentNode::checkReady(const ros::WallTimerEvent&) {
  if (ready_) return;
  std::string missing;
  auto need = [&](bool ok, const std::string& what) {
    if (!ok) missing += (missing.empty() ? "" : ", ") + what;
  };
  need(plan_seen_, "initial plan");
  need(tick_sub_.getNumPublishers() > 0, "tick publisher");
  need(world_sub_.getNumPublishers() > 0, "world_state publisher");
  need(state_pub_.getNumSubscribers() > 0, "agent_state subscriber");
  need(report_pub_.getNumSubscribers() > 0, "tick_report subscriber");
  // The relay's four links: it hears this agent's requests and replies, and sends it every
  // request and the replies to its own.
  need(help_pub_.getNumSubscribers() > 0, "relay of help_request");
  need(reply_pub_.getNumSubscribers() > 0, "relay of willingness_reply");
  need(help_sub_.getNumPublishers() > 0, "help_request from the relay");
  need(reply_sub_.getNumPublishers() > 0, "willingness_reply from the relay");
  need(gone_sub_.getNumPublishers() > 0, "departures publisher");
  need(liveness_sub_.getNumPublishers() > 0, "liveness link");
  // A peer the environment reported gone (it died before tick 0) is not waited for.
  std::vector<std::string> services = {"lock_task", "lock_planner", "request_replan"};
  for (const auto& a : mission_.agents) {
    if (a.name != params_.agent && !gone_.count(a.name)) services.push_back(a.name + "/assign_task");
  }
  if (missing.empty() && !services_.allRegistered(nh_, services)) need(false, "services " + services_.missing());
  if (!missing.empty()) {
    glocal_ros::logNotReady(wait_log_, params_.agent, missing);
    return;
  }
  // Persistent clients only now: one made before its server exists stays invalid for good.
  lock_task_ = nh_.serviceClient<glocal_msgs::LockTask>("lock_task", /*persistent=*/true);
  lock_planner_ = nh_.serviceClient<glocal_msgs::LockPlanner>("lock_planner", true);
  // assign_task and request_replan get a fresh, time-bounded connection per call
  // (glocal_ros/service_call.h): their servers may die, hang or respawn.
  ready_ = true;
  ready_timer_.stop();
  link_watch_->stop();  // every link is up; a subscription made anew now could miss a message
  gone_sub_.shutdown();  // from tick 0 on, a death is a failure the world state reports
  glocal_msgs::TickReport r;
  r.reporter = params_.agent;
  r.kind = glocal_msgs::TickReport::READY;
  report_pub_.publish(r);
}

void AgentNode::report(std::uint32_t tick, bool leaving) {
  glocal_msgs::TickReport r;
  r.reporter = params_.agent;
  r.tick = tick;
  r.kind = leaving ? glocal_msgs::TickReport::LEAVING : glocal_msgs::TickReport::UPDATE;
  report_pub_.publish(r);
  if (leaving) ROS_WARN("%s: broken at tick %u, leaving the mission", params_.agent.c_str(), tick);
}

void AgentNode::publishState(const StateReport& state) {
  state_pub_.publish(stateToMsg(mission_, params_.agent, state));
}

void AgentNode::negotiate(NegotiationJob job) { worker_->push(std::move(job)); }

void AgentNode::onPlan(const glocal_msgs::Plan& msg) {
  try {
    session_->plan(planFromMsg(mission_, self_, msg));
  } catch (const std::exception& e) {
    ROS_ERROR("%s: ignoring plan %lu: %s", params_.agent.c_str(), static_cast<unsigned long>(msg.plan_id), e.what());
    return;
  }
  plan_watch_.planSeen(msg.plan_id, msg.requested_tick);
  plan_seen_ = true;
}

void AgentNode::onWorld(const glocal_msgs::WorldState& msg) {
  if (session_->left() || loss_->drop()) return;
  if (static_cast<long long>(msg.tick) <= session_->lastWorldTick()) return;  // sent again (message loss)
  try {
    session_->world(worldFromMsg(mission_, msg));
  } catch (const std::exception& e) {
    ROS_ERROR("%s: ignoring world state %u: %s", params_.agent.c_str(), msg.tick, e.what());
  }
}

bool AgentNode::onNotifyFailure(glocal_msgs::NotifyFailure::Request& req, glocal_msgs::NotifyFailure::Response& res) {
  std::string error;
  const std::optional<Notice> notice = noticeFromRequest(mission_, req, error);
  if (!notice) ROS_ERROR("%s: %s", params_.agent.c_str(), error.c_str());
  res.ack = notice && session_->notice(*notice);
  return true;
}

void AgentNode::onHelpRequest(const glocal_msgs::HelpRequest& request) {
  if (request.requester == params_.agent || session_->left() || loss_->drop()) return;
  const int task = mission_.taskIndex(request.task);
  if (task < 0) return;
  const std::optional<Reply> reply = session_->replyTo(task);
  if (!reply) return;
  glocal_msgs::WillingnessReply msg;
  msg.request_id = request.request_id;
  msg.requester = request.requester;
  msg.responder = params_.agent;
  msg.task = request.task;
  msg.willingness = reply->willingness;
  msg.utility = reply->utility;
  msg.tick = request.tick;
  reply_pub_.publish(msg);
}

}  // namespace glocal_agent
