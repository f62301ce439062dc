#include "glocal_agent/agent_node.h"

#include <glocal_msgs/Heartbeat.h>
#include <glocal_msgs/LockPlanner.h>
#include <glocal_msgs/LockTask.h>
#include <glocal_msgs/RequestReplan.h>
#include <glocal_msgs/TaskAllocation.h>
#include <glocal_msgs/TickReport.h>


#include "glocal_agent/repair_forecast.h"
#include "glocal_core/mission_error.h"
#include "glocal_ros/conversions.h"
#include "glocal_ros/params.h"

namespace glocal_agent {

namespace {
std::uint8_t stateCode(Mode mode) { return static_cast<std::uint8_t>(mode); }
}  // namespace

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
  core_ = std::make_unique<AgentCore>(mission_, self_, params_.run.tick_s, glocal::ReplanTiming::of(params_.run),
                                      params_.disposition);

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
  link_watch_->watch(tick_sub_, [this, fast] { return nh_.subscribe("tick", 4, &AgentNode::onTick, this, fast); });
  link_watch_->watch(world_sub_, [this, fast] { return nh_.subscribe("world_state", 4, &AgentNode::onWorld, this, fast); });
  link_watch_->watchLatched(
      plan_sub_, [this, fast] { return nh_.subscribe("plan", 4, &AgentNode::onPlan, this, fast); },
      [this] { return plan_seen_; });
  link_watch_->watch(help_sub_, [this, fast] {
    return nh_.subscribe("help_request", 256, &AgentNode::onHelpRequest, this, fast);
  });
  link_watch_->watch(reply_sub_, [this, fast] {
    return nh_.subscribe(params_.agent + "/willingness_reply", 1024, &AgentNode::onReply, this, fast);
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
  assign_srv_ = nh_.advertiseService(params_.agent + "/assign_task", &AgentNode::onAssignTask, this);
  // The mission is over: end now, while the environment ends, rather than when roslaunch stops
  // the agents ten at a time (0.6 s of a 10-agent launch's end, docs/design.md §13).
  const boost::function<void(const glocal_msgs::MissionResult::ConstPtr&)> end = [](const auto&) { ros::shutdown(); };
  result_sub_ = nh_.subscribe<glocal_msgs::MissionResult>("mission_result", 1, end);
  // Liveness (docs/faults.md: heartbeats from the main spinner, so a hung process goes silent;
  // and a link from the environment, which it sees drop when this process dies.
  heartbeat_pub_ = nh_.advertise<glocal_msgs::Heartbeat>("heartbeat", n * 2);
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
  strategy_ = makeRepairStrategy(params_.run);
  dispositions_ = teamDispositions(mission_, params_.run);
  loss_ = std::make_unique<glocal::MessageLoss>(params_.run.message_loss, params_.seed,
                                                static_cast<std::uint64_t>(self_ + 1));
  if (loss_->enabled()) {
    // Lossy links (docs/faults.md): this agent's state goes again until the world state of its
    // tick shows the environment has it (help requests: NegotiatorConfig::of).
    resend_timer_ = nh_.createWallTimer(ros::WallDuration(params_.run.resend_s), [this](const ros::WallTimerEvent&) {
      if (last_state_ && static_cast<long long>(last_state_->tick) > last_world_tick_ && !left_)
        state_pub_.publish(*last_state_);
    });
  }
  negotiator_ = std::make_unique<Negotiator>(NegotiatorConfig::of(params_.run, params_.agent, self_, params_.seed),
                                             static_cast<NegotiationPort&>(*this));
  worker_ = std::thread(&AgentNode::workerLoop, this);
  ready_timer_ = nh_.createWallTimer(ros::WallDuration(0.05), &AgentNode::checkReady, this);
}

AgentNode::~AgentNode() {
  {
    std::lock_guard<std::mutex> lock(job_mutex_);
    stopping_ = true;
  }
  job_cv_.notify_all();
  plan_watch_.stop();
  negotiator_->replies().stop();
  if (worker_.joinable()) worker_.join();
}

// Every link of the protocol must be connected before the clock may start, or the first
// messages would be lost. Counts include this node's own (intra-process) links.
void AgentNode::checkReady(const ros::WallTimerEvent&) {
  if (ready_) return;
  const std::size_t n = mission_.agents.size();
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
  for (std::size_t a = 0; a < n; ++a) {
    if (static_cast<int>(a) != self_ && !gone_.count(mission_.agents[a].name)) {
      services.push_back(mission_.agents[a].name + "/assign_task");
    }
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
  report(0, glocal_msgs::TickReport::READY);
}

void AgentNode::report(std::uint32_t tick, std::uint8_t kind) {
  glocal_msgs::TickReport r;
  r.reporter = params_.agent;
  r.tick = tick;
  r.kind = kind;
  report_pub_.publish(r);
}

void AgentNode::onPlan(const glocal_msgs::Plan& msg) {
  PlanView plan;
  plan.plan_id = msg.plan_id;
  plan.requested_tick = msg.requested_tick;
  plan.effective_tick = msg.effective_tick;
  try {
    plan.tasks = glocal_ros::assignmentsFromMsg(mission_, msg).at(self_);
  } catch (const std::exception& e) {
    ROS_ERROR("%s: ignoring plan %lu: %s", params_.agent.c_str(), static_cast<unsigned long>(msg.plan_id), e.what());
    return;
  }
  {
    std::lock_guard<std::mutex> lock(core_mutex_);
    core_->offerPlan(std::move(plan));
  }
  plan_watch_.planSeen(msg.plan_id, msg.requested_tick);
  plan_seen_ = true;
  if (waiting_tick_) {
    const std::uint32_t t = *waiting_tick_;
    waiting_tick_.reset();
    runTick(t);
  }
}

void AgentNode::onTick(const glocal_msgs::Tick& tick) {
  if (left_) return;
  if (!tickRunnable(tick.tick, last_world_tick_)) {
    early_tick_ = tick.tick;
    return;
  }
  runTick(tick.tick);
}

void AgentNode::runTick(std::uint32_t t) {
  AgentCore::TickStatus status;
  {
    std::lock_guard<std::mutex> lock(core_mutex_);
    if (core_->broken()) return;
    status = core_->tick(t);
  }
  if (status == AgentCore::TickStatus::WaitForPlan) {
    waiting_tick_ = t;  // resumed by onPlan
    return;
  }
  publishState(t);
}

void AgentNode::publishState(std::uint32_t tick) {
  glocal_msgs::AgentState s;
  std::lock_guard<std::mutex> lock(core_mutex_);
  const RouteExecutor& ex = core_->executor();
  s.agent = params_.agent;
  s.tick = tick;
  s.x = ex.position().x;
  s.y = ex.position().y;
  s.state = stateCode(core_->stateMachine().mode());
  s.current_task = ex.currentTask() >= 0 ? mission_.tasks[ex.currentTask()].name : "";
  s.work_done_s = ex.workDone();
  s.allocated_tasks = glocal_ros::taskNames(mission_, std::vector<int>(ex.route().begin(), ex.route().end()));
  s.completed_now = glocal_ros::taskNames(mission_, core_->completedNow());
  state_pub_.publish(s);
  if (loss_->enabled()) last_state_ = s;
}

void AgentNode::onWorld(const glocal_msgs::WorldState& msg) {
  if (left_ || loss_->drop()) return;
  // Under message loss the environment sends each world state again until the next tick.
  if (static_cast<long long>(msg.tick) <= last_world_tick_) return;
  last_world_tick_ = msg.tick;
  WorldView world;
  world.tick = msg.tick;
  world.completed.assign(mission_.tasks.size(), false);
  world.allocated.assign(mission_.agents.size(), {});
  world.broken.assign(mission_.agents.size(), false);
  world.positions.assign(mission_.agents.size(), glocal::Vec2{});
  world.lost.assign(mission_.agents.size(), 0);
  world.replan_pending = msg.replan_pending;
  world.replan_requested_tick = msg.replan_requested_tick;
  try {
    for (int t : glocal_ros::taskIndices(mission_, msg.completed_tasks, "world_state")) world.completed[t] = true;
    for (const auto& s : msg.agents) {
      const int a = mission_.agentIndex(s.agent);
      if (a < 0) continue;
      world.allocated[a] = glocal_ros::taskIndices(mission_, s.allocated_tasks, "world_state");
      world.broken[a] = s.state == glocal_msgs::AgentState::BROKEN;
      world.positions[a] = glocal::Vec2{s.x, s.y};
      for (const auto& c : s.lost_capabilities) {
        const int k = mission_.capabilityIndex(c);
        if (k < 0) throw std::invalid_argument("world_state: unknown capability '" + c + "' of " + s.agent);
        world.lost[a] |= glocal::CapabilityMask{1} << k;
      }
    }
  } catch (const std::exception& e) {
    ROS_ERROR("%s: ignoring world state %u: %s", params_.agent.c_str(), msg.tick, e.what());
    return;
  }
  bool broken;
  {
    std::lock_guard<std::mutex> lock(core_mutex_);
    // The environment declared this agent failed (it was hung and has resumed, or its link
    // dropped): it is out of the mission, whatever it thinks of itself.
    const bool declared = world.broken[self_];
    core_->observeWorld(std::move(world));
    if (declared && !core_->broken()) core_->onFailure(self_);
    broken = core_->broken();
  }
  if (broken) {
    left_ = true;
    report(msg.tick, glocal_msgs::TickReport::LEAVING);
    ROS_WARN("%s: broken at tick %u, leaving the mission", params_.agent.c_str(), msg.tick);
    return;
  }
  if (job_ && job_->tick == msg.tick) {
    // The report for this tick is sent by the worker when the negotiation is over: that is what
    // holds the clock during it.
    {
      std::lock_guard<std::mutex> lock(job_mutex_);
      jobs_.push_back(*job_);
    }
    job_.reset();
    job_cv_.notify_one();
  } else if (notified_tick_ == static_cast<long long>(msg.tick)) {
    report(msg.tick, glocal_msgs::TickReport::UPDATE);  // told, with nothing to negotiate
  }
  if (early_tick_ && tickRunnable(*early_tick_, last_world_tick_)) {
    const std::uint32_t t = *early_tick_;
    early_tick_.reset();
    runTick(t);
  }
}

bool AgentNode::onNotifyFailure(glocal_msgs::NotifyFailure::Request& req, glocal_msgs::NotifyFailure::Response& res) {
  notified_tick_ = req.tick;  // whatever follows, the clock now awaits this agent's report of the tick
  // kind "allocation" (approach agents): a round over the named tasks, nobody failed.
  const bool allocation = req.kind == "allocation";
  const bool partial = req.kind == "partial";
  const int failed = allocation ? -1 : mission_.agentIndex(req.failed_agent);
  const int lost = partial ? mission_.capabilityIndex(req.capability) : -1;
  res.ack = (allocation || failed >= 0) && (!partial || lost >= 0);
  if (!res.ack) {
    ROS_ERROR("%s: notify_failure: unknown agent '%s' or capability '%s'", params_.agent.c_str(), req.failed_agent.c_str(),
              req.capability.c_str());
    return true;
  }
  std::vector<int> pending;
  // A real fault (crash, hang): the environment names the tasks to repair, since the failed
  // agent's allocation may have changed after its last report (a task just awarded to it, a
  // plan it never adopted); so it does for a partial failure (the tasks needing the capability)
  // and an allocation round. An injected full failure: the paper's rule, from this agent's world view.
  const bool named_tasks = req.cause == "crash" || req.cause == "hang" || partial || allocation;
  std::vector<int> named;
  if (named_tasks) {
    try {
      named = glocal_ros::taskIndices(mission_, req.tasks, "notify_failure");
    } catch (const std::exception& e) {
      ROS_ERROR("%s: %s", params_.agent.c_str(), e.what());
      res.ack = false;
      return true;
    }
  }
  {
    std::lock_guard<std::mutex> lock(core_mutex_);
    if (core_->broken()) return true;
    pending = core_->onFailure(failed, named_tasks ? &named : nullptr, lost);
  }
  if (failed == self_ && !partial) return true;
  // Only handled once the world state of this tick is in (onWorld): short callback, no calls.
  job_ = NegotiationJob{req.tick, failed, std::move(pending), lost};
  return true;
}

bool AgentNode::onAssignTask(glocal_msgs::AssignTask::Request& req, glocal_msgs::AssignTask::Response& res) {
  const int task = mission_.taskIndex(req.task);
  std::lock_guard<std::mutex> lock(core_mutex_);
  res.accepted = task >= 0 && !core_->broken();
  if (res.accepted) core_->award(task);
  return true;
}

void AgentNode::onHelpRequest(const glocal_msgs::HelpRequest& request) {
  if (request.requester == params_.agent || left_ || loss_->drop()) return;
  const int task = mission_.taskIndex(request.task);
  if (task < 0) return;
  Reply reply;
  {
    std::lock_guard<std::mutex> lock(core_mutex_);
    if (core_->broken()) return;  // a broken agent does not communicate
    reply = core_->replyTo(task);
  }
  glocal_msgs::WillingnessReply msg;
  msg.request_id = request.request_id;
  msg.requester = request.requester;
  msg.responder = params_.agent;
  msg.task = request.task;
  msg.willingness = reply.willingness;
  msg.utility = reply.utility;
  msg.tick = request.tick;
  reply_pub_.publish(msg);
}

void AgentNode::onReply(const glocal_msgs::WillingnessReply& msg) {
  if (msg.requester != params_.agent || loss_->drop()) return;
  negotiator_->replies().add(msg.request_id, Reply{msg.responder, msg.willingness, msg.utility});
}

}  // namespace glocal_agent
