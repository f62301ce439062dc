#include "glocal_environment/environment_node.h"

#include <algorithm>

#include <glocal_msgs/Heartbeat.h>
#include <glocal_msgs/MissionResult.h>
#include <glocal_msgs/TickReport.h>

#include "glocal_environment/environment_messages.h"
#include "glocal_ros/conversions.h"
#include "glocal_ros/master_state.h"
#include "glocal_ros/node_main.h"
#include "glocal_ros/params.h"
#include "glocal_ros/service_call.h"

namespace glocal_environment {

namespace {
double now_s() { return ros::WallTime::now().toSec(); }
}  // namespace

double EnvironmentNode::elapsed_s() const { return now_s() - started_s_; }

// The environment's keys are environment/<key> of the run namespace: no private ones.
EnvironmentNode::EnvironmentNode(ros::NodeHandle& nh, ros::NodeHandle& /*nh_private*/) : nh_(nh) {
  mission_ = glocal_ros::loadMissionParam(nh);
  params_ = loadEnvironmentNodeParams(nh, mission_);
  session_ = std::make_unique<EnvironmentSession>(mission_, params_.run, params_.seed, now_s());
  if (params_.respawn) journal_ = openJournal(nh, *session_, now_s());
  started_s_ = journal_ ? journal_->file->startedS() : now_s();  // a respawn: the result's wall time is the launch's
  holding_ = journal_ && journal_->resumed.entries > 0;
  liveness_ = std::make_unique<LivenessMonitor>(mission_.agents.size(), params_.run.agent_timeout_s, now_s());
  loss_ = std::make_unique<glocal::MessageLoss>(params_.run.message_loss, params_.seed, 0);
  advertise();
  startWatchdog();
  // Nobody reports the next tick before its world state is out, so the notifier is always done
  // with tick t before tick t + 1 can close: announcements never overlap.
  replan_follower_ = std::make_unique<OrphanedReplanFollower>(
      *session_, [this](std::uint32_t t) { return requestOrphanedReplan(t); }, [this] { tryProcess(); });
  notifier_ = std::make_unique<glocal::WorkQueue<TickOutcome>>([this](TickOutcome& out) { announce(out); });
  ROS_INFO("environment: %s", startLine(mission_, params_).c_str());
  if (journal_ && journal_->resumed.result) record(*journal_->resumed.result);  // it had ended: the result again
}

void EnvironmentNode::advertise() {
  report_pub_ = nh_.advertise<glocal_msgs::TickReport>("tick_report", 8, /*latch=*/true);
  tick_state_pub_ = nh_.advertise<glocal_msgs::TickReport>("tick_state", 1, /*latch=*/true);
  // The agents count on departures; the map is for RViz and the navigation stack.
  departures_pub_ = advertiseLatched(nh_, "departures", departuresMsg(session_->goneBeforeStart()));
  map_pub_ = advertiseMap(nh_, mission_);
  notices_ = std::make_unique<NoticeSender>(nh_, mission_, *session_, params_.run.agent_timeout_s);
  result_pub_ = nh_.advertise<glocal_msgs::MissionResult>("mission_result", 1, /*latch=*/true);
  link_watch_ = std::make_unique<glocal_ros::LinkWatch>(nh_, params_.run.relink_check_s, kEnvironment);
  // Lossy links: the latest world state and update go again until the mission ends.
  world_ = std::make_unique<WorldBroadcast>(
      nh_, *link_watch_, mission_, senders_, params_.run.world_keyframe_period_ticks,
      loss_->enabled() ? params_.run.resend_s : 0.0, [this] { return !session_->finished(); });
  link_watch_->subscribe(state_sub_, nh_, "agent_state", mission_.agents.size() * 4, &EnvironmentNode::onAgentState,
                         this);
  if (params_.run.time == glocal::TimeMode::Wall) {
    agent_events_ = std::make_unique<AgentEventListener>(
        nh_, mission_, *session_, params_.run.motion == glocal::Motion::Navigation,
        [this](int agent, const std::string& why) { declareFailed(agent, FailureCause::Navigation, why); });
  }
  link_watch_->subscribe(plan_sub_, nh_, "plan", 4, &EnvironmentNode::onPlan, this);
  lock_task_srv_ = nh_.advertiseService("lock_task", &EnvironmentNode::onLockTask, this);
  lock_planner_srv_ = nh_.advertiseService("lock_planner", &EnvironmentNode::onLockPlanner, this);
  ready_timer_ = nh_.createWallTimer(ros::WallDuration(0.05), &EnvironmentNode::checkReady, this);
  prestart_timer_ =
      nh_.createWallTimer(ros::WallDuration(params_.run.relink_check_s), &EnvironmentNode::repeatPrestartReports, this);
}

// The stall watchdog, the liveness links and the heartbeats run on a queue and thread of their
// own: an agent that hangs while being told of a failure does not block them.
void EnvironmentNode::startWatchdog() {
  const std::size_t n = mission_.agents.size();
  ros::NodeHandle watch = watchdog_queue_.handle(nh_);
  watchdog_timer_ = watch.createWallTimer(ros::WallDuration(1.0), &EnvironmentNode::watchdog, this);
  for (const auto& a : mission_.agents) {
    liveness_pub_.push_back(watch.advertise<glocal_msgs::Heartbeat>(a.name + "/liveness", 1));
  }
  link_watch_->subscribe(heartbeat_sub_, watch, "heartbeat", n * 4, &EnvironmentNode::onHeartbeat, this);
  liveness_timer_ = watch.createWallTimer(ros::WallDuration(0.1), &EnvironmentNode::checkLiveness, this);
  watchdog_queue_.start();
}

EnvironmentNode::~EnvironmentNode() {
  session_->stop();  // a re-plan follow-up stops waiting, a notice round ends
  watchdog_queue_.stop();    // no liveness verdict or stall from now on
  replan_follower_.reset();  // its waits ended; one that aborts the mission still has the notifier
  notifier_.reset();
}

void EnvironmentNode::checkReady(const ros::WallTimerEvent&) {
  if (session_->ready()) return;
  // Every live agent (after a respawn, the dead ones are out of the mission already).
  const std::vector<bool> out = session_->brokenAgents();
  const std::size_t n = senders_.agentNodes(std::count(out.begin(), out.end(), false));
  readiness_.begin();
  readiness_.need(state_sub_.getNumPublishers() >= n, "agent_state publishers");
  readiness_.need(heartbeat_sub_.getNumPublishers() >= n, "heartbeat publishers");
  readiness_.need(world_->updateSubscribers() >= n, "world_update subscribers");
  readiness_.need(report_pub_.getNumSubscribers() > 0, "tick_report subscriber");
  readiness_.need(!agent_events_ || agent_events_->linked(n), "tick_report and navigation_events publishers");
  // A crash is told from a hang by a liveness link that dropped: an agent whose link the
  // watchdog has not yet seen up would, killed now, only be found silent 5 s later.
  const std::vector<int> unlinked = liveness_->neverLinked(out);
  readiness_.need(unlinked.empty(), "liveness links (" + mission_.agentList(unlinked, " ") + ")");
  const bool others_missing = readiness_.anyMissing();
  readiness_.need(plan_sub_.getNumPublishers() > 0, "plan publisher");
  readiness_.needServices(nh_, notifyServices(mission_, out));
  // A planner that is slow to come up delays the start, it never ends the run (watchdog).
  waiting_for_planner_only_ = !others_missing && readiness_.anyMissing();
  if (!readiness_.done()) return;
  liveness_->restart(now_s());
  session_->markReady();
  ready_timer_.stop();
  link_watch_->stop();  // every link is up; a subscription made anew now could miss a message
  ROS_INFO("environment: every node connected; liveness watched from now on");
  if (journal_ && session_->ticking()) return resume();
  publishReport(kEnvironment, 0, glocal_msgs::TickReport::READY);
  holding_ = false;  // a respawn before tick 0 closes it only now
  tryProcess();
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
  std::lock_guard<std::mutex> lock(report_mutex_);  // the notifier and the watchdog both report
  if (kind == glocal_msgs::TickReport::UPDATE) session_->announced(tick, awaited);
  report_pub_.publish(glocal_ros::tickReport(reporter, tick, kind, awaited));
  // Latched, what a respawned clock resumes from: the barrier as this node left it.
  if (const auto b = session_->barrierState())
    tick_state_pub_.publish(glocal_ros::tickReport(kEnvironment, b->tick, glocal_msgs::TickReport::UPDATE, b->awaited));
}

void EnvironmentNode::watchdog(const ros::WallTimerEvent&) {
  const std::optional<Stall> stall = session_->stalled(now_s(), waiting_for_planner_only_);
  if (!stall) return;
  ROS_FATAL("environment: no progress for %.0f s at tick %u (states missing from: %s%s); giving up", stall->idle_s,
            stall->tick, stall->waitingFor(mission_).c_str(), stall->ready ? "" : "; not all nodes connected");
  exit_code_ = 3;
  // What was finished is kept: the result so far, with the cause.
  if (const auto result = session_->finishEarly(elapsed_s(), stall->why(mission_))) record(*result);
  if (!params_.respawn) ros::shutdown();  // else mission_end ends the launch
}

std::string EnvironmentNode::shutdownCause() {
  const std::string gone = glocal_ros::silentNodes(nh_, {"mission_end"}, " and the ");
  return gone.empty() ? "" : "the " + gone + " died; ";
}

void EnvironmentNode::onShutdown() {
  if (journal_) journal_->discard();  // an orderly end: nobody resumes this launch
  // Shut down (roslaunch, a signal) before the mission ended: the result so far, with the cause.
  if (session_->finished()) return;
  const auto result = session_->finishShutDown(elapsed_s(), ros::ok() ? shutdownCause() : "");
  if (!result) return;
  exit_code_ = kShutDownExit;
  record(*result);
}

void EnvironmentNode::onAgentState(const ros::MessageEvent<const glocal_msgs::AgentState>& event) {
  const glocal_msgs::AgentState& msg = *event.getMessage();
  // The sender first: a forged state must not take a draw of the message-loss model.
  if (!fromAgent(event.getPublisherName(), msg.agent, "agent_state")) return;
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
  if (holding_) return;
  if (std::optional<TickOutcome> out = session_->closeTick(now_s())) handleClosed(std::move(*out));
}

void EnvironmentNode::handleClosed(TickOutcome out) {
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
  notifier_->push(std::move(out));
}

void EnvironmentNode::publishWorld(std::uint32_t t) { world_->publish(worldToMsg(mission_, session_->snapshot(t))); }

bool EnvironmentNode::fromAgent(const std::string& caller, const std::string& agent, const char* what) {
  if (senders_.isAgent(caller, agent)) return true;
  GLOCAL_REFUSED("environment: refused %s of '%s' from %s", what, agent.c_str(), caller.c_str());
  return false;
}

bool EnvironmentNode::onLockTask(
    ros::ServiceEvent<glocal_msgs::LockTask::Request, glocal_msgs::LockTask::Response>& event) {
  const auto& req = event.getRequest();
  if (!fromAgent(event.getCallerName(), req.agent, "lock_task")) return true;  // not granted
  const LockResult r = session_->lockTask(req.agent, req.task, req.acquire);
  event.getResponse().granted = r.granted;
  event.getResponse().holder = r.holder;
  return true;
}

bool EnvironmentNode::onLockPlanner(
    ros::ServiceEvent<glocal_msgs::LockPlanner::Request, glocal_msgs::LockPlanner::Response>& event) {
  const auto& req = event.getRequest();
  if (!fromAgent(event.getCallerName(), req.agent, "lock_planner")) return true;  // not granted
  const EnvironmentSession::PlannerLock r = session_->lockPlanner(req.agent, req.acquire);
  event.getResponse().granted = r.result.granted;
  event.getResponse().holder = r.result.holder;
  if (r.started_replan) ROS_INFO("environment: %s locked the planner at tick %u", req.agent.c_str(), r.tick);
  return true;
}

void EnvironmentNode::finish() {
  // The mission is over: the session takes no input from now on, the watchdog returns at once.
  const std::optional<MissionResult> result = session_->finish(elapsed_s());
  if (!result) return;
  record(*result);
  if (loss_->enabled()) ROS_INFO("environment: %s", loss_->summary("agent states").c_str());
  if (params_.respawn) return;  // it stays up, its result latched: mission_end ends the launch
  // Give latched subscribers a moment to receive the result, then end the launch (required node).
  // A connected subscriber has it once publish() returns (written to its socket at once); the
  // moment is for one still connecting.
  auto end_launch = [](const ros::WallTimerEvent&) { ros::shutdown(); };
  shutdown_timer_ = nh_.createWallTimer(ros::WallDuration(0.1), end_launch, /*oneshot=*/true);
}

// The result file (atomically: glocal_environment/mission_result.h), the latched result message
// while ROS still runs, and the summary line.
void EnvironmentNode::record(const MissionResult& result) {
  const WorldBook& world = session_->referee().world();
  if (!writeResultFile(params_.run.result_file, resultToYaml(mission_, world, result))) exit_code_ = 1;
  if (ros::ok()) result_pub_.publish(resultToMsg(mission_, world, result));
  ROS_INFO("environment: %s", summaryLine(mission_, world, result, params_.run.result_file).c_str());
}

}  // namespace glocal_environment
