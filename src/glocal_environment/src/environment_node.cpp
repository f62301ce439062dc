#include "glocal_environment/environment_node.h"

#include <glocal_msgs/FailureNotice.h>
#include <glocal_msgs/MissionResult.h>
#include <glocal_msgs/NotifyFailure.h>
#include <glocal_msgs/TickReport.h>
#include <glocal_msgs/WorldState.h>

#include <cmath>

#include "glocal_ros/conversions.h"
#include "glocal_ros/params.h"
#include "glocal_ros/service_call.h"

namespace glocal_environment {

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
  referee_ = std::make_unique<Referee>(mission_, params_, seed_);
  loss_ = std::make_unique<glocal::MessageLoss>(params_.message_loss, seed_, 0);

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
      std::lock_guard<std::mutex> lock(mutex_);
      if (last_world_ && !finished_) world_pub_.publish(*last_world_);
    });
  }
  last_progress_ = ros::WallTime::now();
  ros::NodeHandle watch(nh_);
  watch.setCallbackQueue(&watchdog_queue_);
  watchdog_timer_ = watch.createWallTimer(ros::WallDuration(1.0), &EnvironmentNode::watchdog, this);
  linked_.assign(n, false);
  last_heartbeat_.assign(n, ros::WallTime::now());
  for (const auto& a : mission_.agents) {
    liveness_pub_.push_back(watch.advertise<glocal_msgs::Heartbeat>(a.name + "/liveness", 1));
  }
  link_watch_->watch(heartbeat_sub_, [this, n, fast] {
    ros::NodeHandle on_watchdog(nh_);
    on_watchdog.setCallbackQueue(&watchdog_queue_);
    return on_watchdog.subscribe("heartbeat", n * 4, &EnvironmentNode::onHeartbeat, this, fast);
  });
  liveness_timer_ = watch.createWallTimer(ros::WallDuration(0.1), &EnvironmentNode::checkLiveness, this);
  watchdog_spinner_ = std::make_unique<ros::AsyncSpinner>(1, &watchdog_queue_);
  watchdog_spinner_->start();
  notifier_ = std::thread(&EnvironmentNode::notifierLoop, this);
  ROS_INFO("environment: mission %s, %zu agents, %zu tasks, approach %s, %d failures, seed %lu", mission_.name.c_str(),
           n, mission_.tasks.size(), glocal::name(params_.approach), params_.failures,
           static_cast<unsigned long>(seed_));
}

EnvironmentNode::~EnvironmentNode() {
  {
    std::lock_guard<std::mutex> lock(notify_mutex_);
    stop_notifier_ = true;
  }
  notify_cv_.notify_all();
  plan_cv_.notify_all();
  if (notifier_.joinable()) notifier_.join();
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
  if (ready_) return;
  const std::size_t n = mission_.agents.size();
  std::string missing;
  auto need = [&](bool ok, const std::string& what) {
    if (!ok) missing += (missing.empty() ? "" : ", ") + what;
  };
  need(state_sub_.getNumPublishers() >= n, "agent_state publishers");
  need(heartbeat_sub_.getNumPublishers() >= n, "heartbeat publishers");
  need(world_pub_.getNumSubscribers() >= n, "world_state subscribers");
  need(report_pub_.getNumSubscribers() > 0, "tick_report subscriber");
  {
    // A crash is told from a hang by a liveness link that dropped (checkLiveness): an agent whose
    // link the watchdog has not yet seen up would, killed now, only be found silent 5 s later.
    std::lock_guard<std::mutex> lock(mutex_);
    std::string unlinked;
    for (std::size_t a = 0; a < n; ++a) {
      if (!linked_[a]) unlinked += (unlinked.empty() ? "" : " ") + mission_.agents[a].name;
    }
    need(unlinked.empty(), "liveness links (" + unlinked + ")");
  }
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
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ready_ = true;
    for (auto& t : last_heartbeat_) t = ros::WallTime::now();
  }
  ready_timer_.stop();
  link_watch_->stop();  // every link is up; a subscription made anew now could miss a message
  ROS_INFO("environment: every node connected; liveness watched from now on");
  publishReport(kEnvironment, 0, glocal_msgs::TickReport::READY);
}

void EnvironmentNode::repeatPrestartReports(const ros::WallTimerEvent&) {
  if (ticking_ || finished_) {
    prestart_timer_.stop();
    return;
  }
  std::vector<std::string> gone;
  bool ready = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    gone = gone_before_start_;
    ready = ready_;
  }
  // The barrier and the agents take a repeat as a no-op.
  for (const auto& name : gone) publishReport(name, 0, glocal_msgs::TickReport::LEAVING);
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
  if (finished_) return;
  std::string waiting;
  double idle = 0.0;
  std::uint32_t tick = 0;
  bool ready = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    // Before tick 0 waiting for the planner (the node itself, or its initial plan) is no stall;
    // once plan 0 is out, tick 0 must come within stall_timeout_s like any other tick.
    if (!ticking_ && (waiting_for_planner_only_ || (ready_ && planner_starts_ == 0))) last_progress_ = ros::WallTime::now();
    idle = (ros::WallTime::now() - last_progress_).toSec();
    if (idle < params_.stall_timeout_s) return;
    for (int a : referee_->missingReports()) waiting += " " + mission_.agents[a].name;
    tick = referee_->collectingTick();
    ready = ready_;
  }
  ROS_FATAL("environment: no progress for %.0f s at tick %u (states missing from:%s%s); giving up", idle, tick,
            waiting.empty() ? " none" : waiting.c_str(), ready ? "" : "; not all nodes connected");
  exit_code_ = 3;
  finished_ = true;
  ros::shutdown();
}

void EnvironmentNode::onAgentState(const glocal_msgs::AgentState& msg) {
  if (finished_ || loss_->drop()) return;
  const int a = mission_.agentIndex(msg.agent);
  if (a < 0) {
    ROS_ERROR("environment: state from unknown agent '%s'", msg.agent.c_str());
    return;
  }
  AgentReport r;
  r.agent = a;
  r.tick = msg.tick;
  r.position = {msg.x, msg.y};
  r.mode = msg.state;
  try {
    r.allocated = glocal_ros::taskIndices(mission_, msg.allocated_tasks, "agent_state " + msg.agent);
    r.completed_now = glocal_ros::taskIndices(mission_, msg.completed_now, "agent_state " + msg.agent);
    r.current_task = msg.current_task.empty() ? -1 : mission_.taskIndex(msg.current_task);
  } catch (const std::exception& e) {
    ROS_ERROR("environment: %s", e.what());
    return;
  }
  r.work_done_s = msg.work_done_s;
  bool accepted = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    accepted = referee_->acceptReport(std::move(r));
  }
  if (accepted) tryProcess();
}

void EnvironmentNode::onPlan(const glocal_msgs::Plan& plan) {
  bool arrived = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    arrived = referee_->planArrived(plan.plan_id, plan.requested_tick, plan.effective_tick);
    if (plan.plan_id == 0) ++planner_starts_;
  }
  plan_cv_.notify_all();
  if (arrived) tryProcess();
}

void EnvironmentNode::tryProcess() {
  TickOutcome out;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (finished_ || !referee_->tickReady()) return;
    last_progress_ = ros::WallTime::now();
    out = referee_->closeTick();
    ticking_ = true;
  }
  for (const auto& [a, task] : out.violations) {
    ROS_ERROR("environment: %s completed %s without capability '%s'", mission_.agents[a].name.c_str(),
              mission_.tasks[task].name.c_str(), mission_.capabilities[mission_.tasks[task].capability].c_str());
  }
  if (out.scheduled_failure) ROS_INFO("environment: next failure at tick %u", *out.scheduled_failure);
  if (out.finished) {
    if (!out.aborted.empty()) {
      ROS_FATAL("environment: mission %s cannot be completed: %s", mission_.name.c_str(), out.aborted.c_str());
      exit_code_ = kAbortedExit;
    }
    // The last tick's world state too: its completions end the timeline of a bag and the viz.
    publishWorld(out.tick);
    finish();
    return;
  }
  {
    std::lock_guard<std::mutex> lock(notify_mutex_);
    to_announce_.push_back(std::move(out));
  }
  notify_cv_.notify_one();
}

void EnvironmentNode::publishWorld(std::uint32_t t) {
  std::lock_guard<std::mutex> lock(mutex_);
  glocal_msgs::WorldState w;
  w.tick = t;
  for (std::size_t a = 0; a < mission_.agents.size(); ++a) {
    glocal_msgs::AgentState s;
    s.agent = mission_.agents[a].name;
    s.tick = t;
    const auto& r = referee_->world().latest(static_cast<int>(a));
    if (r) {
      s.x = r->position.x;
      s.y = r->position.y;
      s.state = r->mode;
      s.current_task = r->current_task >= 0 ? mission_.tasks[r->current_task].name : "";
      s.work_done_s = r->work_done_s;
      s.allocated_tasks = glocal_ros::taskNames(mission_, r->allocated);
      s.completed_now = glocal_ros::taskNames(mission_, r->completed_now);
    }
    s.lost_capabilities = mission_.capabilityNames(referee_->world().lost(static_cast<int>(a)));
    if (referee_->world().broken(static_cast<int>(a))) {
      s.state = glocal_msgs::AgentState::BROKEN;
      w.broken_agents.push_back(s.agent);
    }
    w.agents.push_back(s);
  }
  for (std::size_t task = 0; task < mission_.tasks.size(); ++task) {
    if (referee_->world().complete(static_cast<int>(task))) w.completed_tasks.push_back(mission_.tasks[task].name);
  }
  w.replan_pending = referee_->replanPending();
  w.replan_requested_tick = referee_->replanRequestedTick();
  world_pub_.publish(w);
  if (loss_->enabled()) last_world_ = w;
}

bool EnvironmentNode::onLockTask(glocal_msgs::LockTask::Request& req, glocal_msgs::LockTask::Response& res) {
  std::lock_guard<std::mutex> lock(mutex_);
  const LockResult r = referee_->lockTask(req.agent, req.task, req.acquire);
  res.granted = r.granted;
  res.holder = r.holder;
  return true;
}

bool EnvironmentNode::onLockPlanner(glocal_msgs::LockPlanner::Request& req, glocal_msgs::LockPlanner::Response& res) {
  std::lock_guard<std::mutex> lock(mutex_);
  const bool was_pending = referee_->replanPending();
  const LockResult r = referee_->lockPlanner(req.agent, req.acquire);
  res.granted = r.granted;
  res.holder = r.holder;
  if (req.acquire && !was_pending && referee_->replanPending()) {
    ROS_INFO("environment: %s locked the planner at tick %u", req.agent.c_str(), referee_->replanRequestedTick());
  }
  return true;
}

void EnvironmentNode::finish() {
  finished_ = true;
  // The mission is over: the referee no longer changes, the watchdog returns at once.
  MissionResult result = referee_->result();
  const WorldBook& world = referee_->world();
  result.wall_time_s = (ros::WallTime::now() - started_).toSec();
  // Failures that never got injected because the mission ended first are simply absent.
  const std::string yaml = resultToYaml(mission_, world, result);
  if (!params_.result_file.empty()) {
    try {
      writeResult(params_.result_file, yaml);
    } catch (const std::exception& e) {
      ROS_FATAL("environment: %s", e.what());
      exit_code_ = 1;
    }
  }
  glocal_msgs::MissionResult m;
  m.mission = mission_.name;
  m.approach = result.approach;
  m.seed = result.seed;
  m.makespan_ticks = result.makespan_ticks;
  m.tick_s = result.tick_s;
  for (const auto& f : result.failures) {
    glocal_msgs::FailureRecord r;
    r.agent = mission_.agents[f.agent].name;
    r.tick = f.tick;
    r.repaired_by = f.repaired_by.empty() ? "none" : f.repaired_by;
    r.cause = glocal_environment::name(f.cause);
    r.kind = glocal_environment::name(f.kind);
    r.capability = f.kind == FailureExtent::Partial ? mission_.capabilities[f.capability] : "";
    m.failures.push_back(r);
  }
  m.replans_planner = result.replans_planner;
  m.replans_agents = result.replans_agents;
  m.tasks_total = mission_.tasks.size();
  m.tasks_completed = world.completedCount();
  m.executions = world.executions();
  for (std::size_t t = 0; t < mission_.tasks.size(); ++t) {
    const auto& c = world.completions()[t];
    if (!c) continue;
    glocal_msgs::TaskCompletion tc;
    tc.task = mission_.tasks[t].name;
    tc.agent = mission_.agents[c->agent].name;
    tc.tick = c->tick;
    m.completions.push_back(tc);
  }
  m.wall_time_s = result.wall_time_s;
  m.aborted = result.aborted;
  result_pub_.publish(m);
  ROS_INFO("environment: mission %s complete: makespan %u ticks, %zu/%zu tasks, %zu executions, %zu failures "
           "(planner %d, agents %d), wall %.2f s%s%s",
           mission_.name.c_str(), m.makespan_ticks, world.completedCount(), mission_.tasks.size(),
           world.executions(), result.failures.size(), result.replans_planner, result.replans_agents,
           result.wall_time_s, params_.result_file.empty() ? "" : ", result ", params_.result_file.c_str());
  if (loss_->enabled()) {
    ROS_INFO("environment: message loss dropped %lu of %lu agent states", static_cast<unsigned long>(loss_->dropped()),
             static_cast<unsigned long>(loss_->seen()));
  }
  // Give latched subscribers a moment to receive the result, then end the launch (required node).
  // A connected subscriber has it once publish() returns (written to its socket at once); the
  // moment is for one still connecting.
  shutdown_timer_ = nh_.createWallTimer(ros::WallDuration(0.1), [](const ros::WallTimerEvent&) { ros::shutdown(); },
                                        /*oneshot=*/true);
}

}  // namespace glocal_environment
