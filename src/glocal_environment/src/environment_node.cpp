#include "glocal_environment/environment_node.h"

#include <glocal_msgs/FailureNotice.h>
#include <glocal_msgs/Heartbeat.h>
#include <glocal_msgs/MissionResult.h>
#include <glocal_msgs/NotifyFailure.h>
#include <glocal_msgs/TickReport.h>

#include "glocal_environment/environment_messages.h"
#include "glocal_ros/master_state.h"
#include "glocal_ros/node_main.h"
#include "glocal_ros/params.h"
#include "glocal_ros/service_call.h"

namespace glocal_environment {

namespace {
double now_s() { return ros::WallTime::now().toSec(); }
}  // namespace

void EnvironmentNode::loadParams(ros::NodeHandle& nh) {
  params_ = glocal_ros::loadSystemParams(nh);
  seed_ = glocal_ros::requireSeed(nh);
  glocal_ros::loadEnvironmentParams(nh, params_, mission_.agents.size());  // environment/<key>
  // agent/replan_*: the environment follows up a re-plan whose requester died, as it would have.
  glocal::RunConfig agent = params_;
  glocal_ros::loadAgentParams(nh, agent, mission_.agentNames());
  replan_retry_ = glocal::ReplanRetryPolicy::of(agent);
}

EnvironmentNode::EnvironmentNode(ros::NodeHandle& nh, ros::NodeHandle& nh_private) : nh_(nh) {
  started_ = ros::WallTime::now();
  mission_ = glocal_ros::loadMissionParam(nh);
  (void)nh_private;  // the environment's keys are environment/<key> of the run namespace
  loadParams(nh);
  session_ = std::make_unique<EnvironmentSession>(mission_, params_, seed_, now_s());
  liveness_ = std::make_unique<LivenessMonitor>(mission_.agents.size(), params_.agent_timeout_s, now_s());
  loss_ = std::make_unique<glocal::MessageLoss>(params_.message_loss, seed_, 0);
  advertise();
  startWatchdog();
  signal_timer_ = nh_.createWallTimer(ros::WallDuration(0.02), &EnvironmentNode::checkSignal, this);
  // Nobody reports the next tick before its world state is out, so the notifier is always done
  // with tick t before tick t + 1 can close: announcements never overlap.
  notifier_ = std::make_unique<glocal::WorkQueue<TickOutcome>>([this](TickOutcome& out) { announce(out); });
  ROS_INFO("environment: mission %s, %zu agents, %zu tasks, approach %s, %d failures, seed %lu", mission_.name.c_str(),
           mission_.agents.size(), mission_.tasks.size(), glocal::name(params_.approach), params_.failures,
           static_cast<unsigned long>(seed_));
}

void EnvironmentNode::advertise() {
  const std::size_t n = mission_.agents.size();
  world_pub_ = nh_.advertise<glocal_msgs::WorldState>("world_state", 4, /*latch=*/true);
  report_pub_ = nh_.advertise<glocal_msgs::TickReport>("tick_report", 8, /*latch=*/true);
  departures_pub_ = nh_.advertise<glocal_msgs::Departures>("departures", 1, /*latch=*/true);
  departures_pub_.publish(glocal_msgs::Departures());  // nobody gone yet: the agents may count on it
  failure_pub_ = nh_.advertise<glocal_msgs::FailureNotice>("failure", 8, /*latch=*/true);
  result_pub_ = nh_.advertise<glocal_msgs::MissionResult>("mission_result", 1, /*latch=*/true);
  link_watch_ = std::make_unique<glocal_ros::LinkWatch>(nh_, params_.relink_check_s, kEnvironment);
  const ros::TransportHints fast = ros::TransportHints().tcpNoDelay();
  link_watch_->watch(state_sub_, [this, n, fast] {
    return nh_.subscribe("agent_state", n * 4, &EnvironmentNode::onAgentState, this, fast);
  });
  link_watch_->watch(plan_sub_, [this, fast] { return nh_.subscribe("plan", 4, &EnvironmentNode::onPlan, this, fast); });
  lock_task_srv_ = nh_.advertiseService("lock_task", &EnvironmentNode::onLockTask, this);
  lock_planner_srv_ = nh_.advertiseService("lock_planner", &EnvironmentNode::onLockPlanner, this);
  ready_timer_ = nh_.createWallTimer(ros::WallDuration(0.05), &EnvironmentNode::checkReady, this);
  prestart_timer_ =
      nh_.createWallTimer(ros::WallDuration(params_.relink_check_s), &EnvironmentNode::repeatPrestartReports, this);
  if (loss_->enabled()) {
    resend_timer_ = nh_.createWallTimer(ros::WallDuration(params_.resend_s), [this](const ros::WallTimerEvent&) {
      std::lock_guard<std::mutex> lock(world_mutex_);
      if (last_world_ && !session_->finished()) world_pub_.publish(*last_world_);
    });
  }
}

// The stall watchdog, the liveness links and the heartbeats run on a queue and thread of their
// own: an agent that hangs while being told of a failure does not block them.
void EnvironmentNode::startWatchdog() {
  const std::size_t n = mission_.agents.size();
  ros::NodeHandle watch(nh_);
  watch.setCallbackQueue(&watchdog_queue_);
  watchdog_timer_ = watch.createWallTimer(ros::WallDuration(1.0), &EnvironmentNode::watchdog, this);
  for (const auto& a : mission_.agents) {
    liveness_pub_.push_back(watch.advertise<glocal_msgs::Heartbeat>(a.name + "/liveness", 1));
  }
  const ros::TransportHints fast = ros::TransportHints().tcpNoDelay();
  link_watch_->watch(heartbeat_sub_, [this, n, fast] {
    ros::NodeHandle on_watchdog(nh_);
    on_watchdog.setCallbackQueue(&watchdog_queue_);
    return on_watchdog.subscribe("heartbeat", n * 4, &EnvironmentNode::onHeartbeat, this, fast);
  });
  liveness_timer_ = watch.createWallTimer(ros::WallDuration(0.1), &EnvironmentNode::checkLiveness, this);
  watchdog_spinner_ = std::make_unique<ros::AsyncSpinner>(1, &watchdog_queue_);
  watchdog_spinner_->start();
}

EnvironmentNode::~EnvironmentNode() {
  session_->stop();  // a re-plan follow-up stops waiting, a notice round ends
  notifier_.reset();
  if (replan_follower_.joinable()) replan_follower_.join();
  // The watchdog's thread, then its timer, before the queue they use goes.
  if (watchdog_spinner_) watchdog_spinner_->stop();
  watchdog_timer_.stop();
  watchdog_timer_ = ros::WallTimer();
  liveness_timer_.stop();
  liveness_timer_ = ros::WallTimer();
  heartbeat_sub_.shutdown();
  for (auto& p : liveness_pub_) p.shutdown();
  watchdog_queue_.clear();
}

void EnvironmentNode::checkReady(const ros::WallTimerEvent&) {
  if (session_->ready()) return;
  const std::size_t n = mission_.agents.size();
  std::string missing;
  auto need = [&](bool ok, const std::string& what) {
    if (!ok) missing += (missing.empty() ? "" : ", ") + what;
  };
  need(state_sub_.getNumPublishers() >= n, "agent_state publishers");
  need(heartbeat_sub_.getNumPublishers() >= n, "heartbeat publishers");
  need(world_pub_.getNumSubscribers() >= n, "world_state subscribers");
  need(report_pub_.getNumSubscribers() > 0, "tick_report subscriber");
  // A crash is told from a hang by a liveness link that dropped: an agent whose link the
  // watchdog has not yet seen up would, killed now, only be found silent 5 s later.
  std::string unlinked;
  for (int a : liveness_->neverLinked()) unlinked += (unlinked.empty() ? "" : " ") + mission_.agents[a].name;
  need(unlinked.empty(), "liveness links (" + unlinked + ")");
  const bool others_missing = !missing.empty();
  need(plan_sub_.getNumPublishers() > 0, "plan publisher");
  if (missing.empty()) {
    std::vector<std::string> services;
    for (const auto& a : mission_.agents) services.push_back(a.name + "/notify_failure");
    if (!services_.allRegistered(nh_, services)) need(false, "services " + services_.missing());
  }
  // A planner that is slow to come up delays the start, it never ends the run (watchdog).
  waiting_for_planner_only_ = !others_missing && !missing.empty();
  if (!missing.empty()) {
    glocal_ros::logNotReady(wait_log_, kEnvironment, missing);
    return;
  }
  liveness_->restart(now_s());
  session_->markReady();
  ready_timer_.stop();
  link_watch_->stop();  // every link is up; a subscription made anew now could miss a message
  ROS_INFO("environment: every node connected; liveness watched from now on");
  publishReport(kEnvironment, 0, glocal_msgs::TickReport::READY);
}

void EnvironmentNode::repeatPrestartReports(const ros::WallTimerEvent&) {
  if (session_->ticking() || session_->finished()) {
    prestart_timer_.stop();
    return;
  }
  // The barrier and the agents take a repeat as a no-op.
  const bool ready = session_->ready();
  for (const auto& name : session_->goneBeforeStart()) publishReport(name, 0, glocal_msgs::TickReport::LEAVING);
  if (ready) publishReport(kEnvironment, 0, glocal_msgs::TickReport::READY);
}

void EnvironmentNode::publishReport(const std::string& reporter, std::uint32_t tick, std::uint8_t kind,
                                    const std::vector<std::string>& awaited) {
  glocal_msgs::TickReport r;
  r.reporter = reporter;
  r.tick = tick;
  r.kind = kind;
  r.awaited = awaited;
  report_pub_.publish(r);
}

void EnvironmentNode::watchdog(const ros::WallTimerEvent&) {
  const std::optional<Stall> stall = session_->stalled(now_s(), waiting_for_planner_only_);
  if (!stall) return;
  std::string waiting;
  for (int a : stall->missing) waiting += (waiting.empty() ? "" : ", ") + mission_.agents[a].name;
  ROS_FATAL("environment: no progress for %.0f s at tick %u (states missing from: %s%s); giving up", stall->idle_s,
            stall->tick, waiting.empty() ? "none" : waiting.c_str(), stall->ready ? "" : "; not all nodes connected");
  exit_code_ = 3;
  // What was finished is kept: the result so far, with the cause.
  const std::string why = !stall->ready ? "stalled before the start: not all nodes connected"
                          : waiting.empty()
                              ? "stalled at tick " + std::to_string(stall->tick)
                              : "stalled at tick " + std::to_string(stall->tick) + " waiting for " + waiting;
  if (const auto result = session_->finishEarly((ros::WallTime::now() - started_).toSec(), why)) record(*result);
  ros::shutdown();
}

void EnvironmentNode::checkSignal(const ros::WallTimerEvent&) {
  if (!glocal_ros::signalled()) return;
  signal_timer_.stop();
  onShutdown();
  ros::shutdown();
}

std::string EnvironmentNode::shutdownCause() {
  std::string gone;
  for (const char* role : {"relay", "clock"}) {
    if (!glocal_ros::nodeAnswers(nh_.resolveName(role))) gone += (gone.empty() ? "" : " and the ") + std::string(role);
  }
  return gone.empty() ? "" : "the " + gone + " died; ";
}

void EnvironmentNode::onShutdown() {
  // Shut down (roslaunch, a signal) before the mission ended: the result so far, with the cause.
  if (session_->finished()) return;
  const std::string cause = ros::ok() ? shutdownCause() : "";
  const std::string why = cause + "shut down before the end, while tick " + std::to_string(session_->collectingTick()) +
                          " was being collected";
  const auto result = session_->finishEarly((ros::WallTime::now() - started_).toSec(), why);
  if (!result) return;
  exit_code_ = kShutDownExit;
  record(*result);
}

void EnvironmentNode::onAgentState(const ros::MessageEvent<const glocal_msgs::AgentState>& event) {
  const glocal_msgs::AgentState& msg = *event.getMessage();
  // The sender first: a forged state must not take a draw of the message-loss model.
  if (!senders_.isAgent(event.getPublisherName(), msg.agent)) {
    GLOCAL_REFUSED("environment: refused agent_state about '%s' from %s", msg.agent.c_str(),
                   event.getPublisherName().c_str());
    return;
  }
  if (session_->finished() || loss_->drop()) return;
  try {
    if (session_->acceptReport(reportFromMsg(mission_, msg))) tryProcess();
  } catch (const std::exception& e) {
    GLOCAL_REFUSED("environment: refused %s", e.what());
  }
}

void EnvironmentNode::onPlan(const ros::MessageEvent<const glocal_msgs::Plan>& event) {
  if (!senders_.is(event.getPublisherName(), "planner")) {
    GLOCAL_REFUSED("environment: refused a plan from %s", event.getPublisherName().c_str());
    return;
  }
  const glocal_msgs::Plan& plan = *event.getMessage();
  if (session_->planArrived(plan.plan_id, plan.requested_tick, plan.effective_tick)) tryProcess();
}

void EnvironmentNode::tryProcess() {
  std::optional<TickOutcome> out = session_->closeTick(now_s());
  if (!out) return;
  for (const auto& [a, task] : out->violations) {
    ROS_ERROR("environment: %s completed %s without capability '%s'", mission_.agents[a].name.c_str(),
              mission_.tasks[task].name.c_str(), mission_.capabilities[mission_.tasks[task].capability].c_str());
  }
  if (out->scheduled_failure) ROS_INFO("environment: next failure at tick %u", *out->scheduled_failure);
  if (out->finished) {
    if (!out->aborted.empty()) {
      ROS_FATAL("environment: mission %s cannot be completed: %s", mission_.name.c_str(), out->aborted.c_str());
      exit_code_ = kAbortedExit;
    }
    // The last tick's world state too: its completions end the timeline of a bag and the viz.
    publishWorld(out->tick);
    finish();
    return;
  }
  notifier_->push(std::move(*out));
}

void EnvironmentNode::publishWorld(std::uint32_t t) {
  std::lock_guard<std::mutex> lock(world_mutex_);
  const glocal_msgs::WorldState w = worldToMsg(mission_, session_->snapshot(t));
  world_pub_.publish(w);
  if (loss_->enabled()) last_world_ = w;
}

bool EnvironmentNode::onLockTask(
    ros::ServiceEvent<glocal_msgs::LockTask::Request, glocal_msgs::LockTask::Response>& event) {
  const auto& req = event.getRequest();
  auto& res = event.getResponse();
  if (!senders_.isAgent(event.getCallerName(), req.agent)) {
    GLOCAL_REFUSED("environment: refused lock_task for '%s' from %s", req.agent.c_str(), event.getCallerName().c_str());
    return true;  // not granted
  }
  const LockResult r = session_->lockTask(req.agent, req.task, req.acquire);
  res.granted = r.granted;
  res.holder = r.holder;
  return true;
}

bool EnvironmentNode::onLockPlanner(
    ros::ServiceEvent<glocal_msgs::LockPlanner::Request, glocal_msgs::LockPlanner::Response>& event) {
  const auto& req = event.getRequest();
  auto& res = event.getResponse();
  if (!senders_.isAgent(event.getCallerName(), req.agent)) {
    GLOCAL_REFUSED("environment: refused lock_planner for '%s' from %s", req.agent.c_str(),
                   event.getCallerName().c_str());
    return true;  // not granted
  }
  const EnvironmentSession::PlannerLock r = session_->lockPlanner(req.agent, req.acquire);
  res.granted = r.result.granted;
  res.holder = r.result.holder;
  if (r.started_replan) ROS_INFO("environment: %s locked the planner at tick %u", req.agent.c_str(), r.tick);
  return true;
}

void EnvironmentNode::finish() {
  // The mission is over: the session takes no input from now on, the watchdog returns at once.
  const std::optional<MissionResult> result = session_->finish((ros::WallTime::now() - started_).toSec());
  if (!result) return;
  record(*result);
  if (loss_->enabled()) {
    ROS_INFO("environment: message loss dropped %lu of %lu agent states", static_cast<unsigned long>(loss_->dropped()),
             static_cast<unsigned long>(loss_->seen()));
  }
  // Give latched subscribers a moment to receive the result, then end the launch (required node).
  // A connected subscriber has it once publish() returns (written to its socket at once); the
  // moment is for one still connecting.
  shutdown_timer_ = nh_.createWallTimer(
      ros::WallDuration(0.1), [](const ros::WallTimerEvent&) { ros::shutdown(); },
      /*oneshot=*/true);
}

// The result file (atomically: glocal_environment/mission_result.h), the latched result message
// while ROS still runs, and the summary line.
void EnvironmentNode::record(const MissionResult& result) {
  const WorldBook& world = session_->referee().world();
  // Failures that never got injected because the mission ended first are simply absent.
  if (!params_.result_file.empty()) {
    try {
      writeResult(params_.result_file, resultToYaml(mission_, world, result));
    } catch (const std::exception& e) {
      ROS_FATAL("environment: %s", e.what());
      exit_code_ = 1;
    }
  }
  if (ros::ok()) result_pub_.publish(resultToMsg(mission_, world, result));
  ROS_INFO(
      "environment: mission %s %s: makespan %u ticks, %zu/%zu tasks, %zu executions, %zu failures "
      "(planner %d, agents %d), wall %.2f s%s%s",
      mission_.name.c_str(), result.aborted.empty() ? "complete" : "ended early", result.makespan_ticks,
      world.completedCount(), mission_.tasks.size(), world.executions(), result.failures.size(), result.replans_planner,
      result.replans_agents, result.wall_time_s, params_.result_file.empty() ? "" : ", result ",
      params_.result_file.c_str());
}

}  // namespace glocal_environment
