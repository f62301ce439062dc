#include "glocal_sim/simulator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "glocal_environment/mission_result.h"
#include "glocal_planner/mission_planner.h"

namespace glocal_sim {

using glocal_agent::LockAnswer;
using glocal_agent::Reply;

// One agent's view of the rest of the system, in memory: the calls the agent node makes as
// service calls and messages, made here as function calls on the other sessions.
class Simulator::Port : public glocal_agent::NegotiationPort, public glocal_agent::AgentSessionPort {
 public:
  Port(Simulator& sim, int self) : sim_(sim), self_(self), name_(sim.mission_.agents[self].name) {}
  void attach(glocal_agent::Negotiator* negotiator) { negotiator_ = negotiator; }

  // AgentSessionPort: the state goes to the environment's session, the job waits for the world.
  void publishState(const glocal_agent::StateReport& s) override {
    glocal_environment::AgentReport r;
    r.agent = self_;
    r.tick = s.tick;
    r.position = s.position;
    r.mode = static_cast<std::uint8_t>(s.mode);
    r.current_task = s.current_task;
    r.work_done_s = s.work_done_s;
    r.allocated = s.allocated;
    r.completed_now = s.completed_now;
    sim_.session_->acceptReport(std::move(r));
  }
  void report(std::uint32_t, bool) override {}  // no clock to hold: the loop runs in order
  void negotiate(glocal_agent::NegotiationJob job) override { sim_.jobs_[self_] = std::move(job); }

  LockAnswer lockTask(int task) override {
    return sim_.session_->lockTask(name_, sim_.mission_.tasks[task].name, true).granted ? LockAnswer::Granted
                                                                                        : LockAnswer::Held;
  }
  LockAnswer lockPlanner() override {
    return sim_.session_->lockPlanner(name_, true).result.granted ? LockAnswer::Granted : LockAnswer::Held;
  }
  std::size_t expectedReplies() override { return sim_.agents_[self_]->expectedReplies(); }
  Reply ownReply(int task) override { return sim_.agents_[self_]->ownReply(task); }
  void publishHelpRequest(int task, std::uint64_t request_id, std::uint32_t) override {
    // Every live agent but the requester answers at once (a broken agent does not communicate).
    for (std::size_t a = 0; a < sim_.agents_.size(); ++a) {
      if (static_cast<int>(a) == self_) continue;
      if (const auto reply = sim_.agents_[a]->replyTo(task)) negotiator_->replies().add(request_id, *reply);
    }
  }
  bool assignTask(const std::string& winner, int task, std::uint64_t, std::uint32_t) override {
    return sim_.agents_.at(sim_.mission_.agentIndex(winner))->award(task);
  }
  void awardSelf(int task) override { sim_.agents_[self_]->awardSelf(task); }
  void publishAllocation(int, std::uint64_t, std::uint32_t, const std::optional<Reply>&) override {}
  bool requestReplan(std::uint32_t tick) override {
    sim_.requestReplan(tick);
    return true;
  }
  void negotiationStarted() override { sim_.agents_[self_]->negotiationStarted(); }
  void negotiationEnded() override { sim_.agents_[self_]->negotiationEnded(); }
  glocal_agent::RepairDecision decideRepair(const glocal_agent::NegotiationJob& job) override {
    return sim_.agents_[self_]->decideRepair(job);
  }

 private:
  Simulator& sim_;
  int self_;
  std::string name_;
  glocal_agent::Negotiator* negotiator_ = nullptr;
};

Simulator::Simulator(const glocal::Mission& mission, const glocal::RunConfig& config,
                     const glocal_planner::GaParams& ga, std::uint64_t seed)
    : mission_(mission),
      config_(config),
      ga_(glocal_planner::runGaParams(ga, seed)),
      timing_(glocal::ReplanTiming::of(config)),
      session_(std::make_unique<glocal_environment::EnvironmentSession>(mission, config, seed, 0.0)),
      jobs_(mission.agents.size()) {
  // replan_strategy lookahead(_last): one prediction shared by every agent of the process (each
  // asks the same question from the same world state; the agent nodes each compute their own).
  std::shared_ptr<const glocal_agent::PlannerLookahead> lookahead;
  if (config.predictsThePlanner()) {
    lookahead = std::make_shared<const glocal_agent::PlannerLookahead>(ga_, config.strategy_lookahead_share,
                                                                       config.strategy_lookahead_seed);
  }
  for (std::size_t a = 0; a < mission.agents.size(); ++a) {
    const std::string& name = mission.agents[a].name;
    ports_.push_back(std::make_unique<Port>(*this, static_cast<int>(a)));
    agents_.push_back(std::make_unique<glocal_agent::AgentSession>(mission, static_cast<int>(a), config, *ports_.back(),
                                                                   false, lookahead));
    glocal_agent::NegotiatorConfig negotiation =
        glocal_agent::NegotiatorConfig::of(config, name, static_cast<int>(a), seed);
    negotiation.resend_s = 0.0;  // in one process no message is lost: nothing to send again
    negotiators_.push_back(std::make_unique<glocal_agent::Negotiator>(negotiation, *ports_.back()));
    ports_.back()->attach(negotiators_.back().get());
  }
  offerPlan(glocal_planner::initialPlan(mission, config.approach, ga_), 0, 0, 0);
}

Simulator::~Simulator() = default;

void Simulator::offerPlan(const glocal::Plan& plan, std::uint64_t plan_id, std::uint32_t requested,
                          std::uint32_t effective) {
  for (std::size_t a = 0; a < agents_.size(); ++a) {
    agents_[a]->plan(glocal_agent::PlanView{plan_id, requested, effective, plan.assignments.at(a)});
  }
  if (plan_id > 0) session_->planArrived(plan_id, requested, effective);
}

// What the environment's world_state says, as the agent node reads it.
glocal_agent::WorldView Simulator::worldView(std::uint32_t tick) const {
  const glocal_environment::WorldSnapshot snap = session_->snapshot(tick);
  glocal_agent::WorldView w;
  w.tick = tick;
  w.completed = snap.completed;
  for (const auto& agent : snap.agents) {
    w.allocated.push_back(agent.latest ? agent.latest->allocated : std::vector<int>{});
    w.positions.push_back(agent.latest ? agent.latest->position : glocal::Vec2{});
    w.broken.push_back(agent.broken);
    w.lost.push_back(agent.lost);
  }
  w.replan_pending = snap.replan_pending;
  w.replan_requested_tick = snap.replan_requested_tick;
  return w;
}

// What the planner node reads from a world state (glocal_ros::progressFromWorld, no task kept in
// progress: agents have dropped their tasks by then).
glocal::MissionProgress Simulator::progress() const {
  const glocal_environment::WorldSnapshot snap = session_->snapshot(0);
  glocal::MissionProgress p = glocal::startProgress(mission_);
  for (std::size_t t = 0; t < mission_.tasks.size(); ++t) p.completed[t] = snap.completed[t];
  for (std::size_t a = 0; a < mission_.agents.size(); ++a) {
    const auto& agent = snap.agents[a];
    p.agents[a].position = agent.latest ? agent.latest->position : glocal::Vec2{0.0, 0.0};  // as an empty AgentState
    p.agents[a].broken = agent.broken;
    p.agents[a].lost = agent.lost;
  }
  return p;
}

void Simulator::requestReplan(std::uint32_t tick) {
  if (request_) return;  // the planner refuses while one is being computed
  request_ = Request{tick, plans_made_++};
}

void Simulator::computeReplan(std::uint32_t now) {
  const Request r = *request_;
  request_.reset();
  const auto started = std::chrono::steady_clock::now();
  glocal::Plan plan =
      glocal_planner::planMission(mission_, glocal::replanningProblem(mission_, progress()), ga_, r.plan_id);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  replan_wall_s_.push_back(wall_s);
  if (config_.replan_model == glocal::ReplanModel::Realtime && config_.max_rate_hz > 0) {
    const auto ticks = static_cast<std::uint32_t>(std::max(1.0, std::ceil(wall_s * config_.max_rate_hz)));
    arriving_ = Arrival{std::move(plan), r, now + ticks - 1};
    return;
  }
  offerPlan(plan, r.plan_id, r.tick, timing_.effectiveTick(r.tick));
}

void Simulator::run(std::uint32_t max_ticks) {
  for (std::uint32_t t = 0; t < max_ticks; ++t) {
    for (std::size_t a = 0; a < agents_.size(); ++a) {
      agents_[a]->tick(t);  // its state goes to the environment's session (Port::publishState)
      if (agents_[a]->waitingForPlan()) {
        throw std::logic_error("glocal_sim: agent " + mission_.agents[a].name + " waits for a plan at tick " +
                               std::to_string(t) + " that was never requested");
      }
    }
    const std::optional<glocal_environment::TickOutcome> closed = session_->closeTick(0.0);
    if (!closed) throw std::logic_error("glocal_sim: tick " + std::to_string(t) + " cannot close");
    const glocal_environment::TickOutcome& out = *closed;
    if (out.finished) return;
    if (out.failed_agent || out.allocation_round) {
      // As the environment node tells them (EnvironmentSession::noticeOrder): the victim first,
      // so it stops (or drops what it can no longer do) before anyone negotiates.
      glocal_agent::Notice notice;
      notice.tick = t;
      notice.failed_agent = out.failed_agent ? *out.failed_agent : -1;
      notice.real = out.cause != glocal_environment::FailureCause::Injected;
      notice.lost_capability = out.kind == glocal_environment::FailureExtent::Partial ? out.capability : -1;
      if (out.namesTasks()) notice.tasks = out.repair_tasks;
      session_->tellInOrder(out, [&](int a) {
        agents_[a]->notice(notice);
        return glocal_environment::EnvironmentSession::Delivery::Answered;
      });
    }
    // Each session takes world state t; one told of a notice queues its negotiation (Port::negotiate).
    const glocal_agent::WorldView world = worldView(t);
    for (auto& agent : agents_) agent->world(world);
    // The planner plans from the first world state after the request (the agents stand still).
    if (request_ && t >= request_->tick + 1) computeReplan(t);
    if (arriving_ && t >= arriving_->at_tick) {
      offerPlan(arriving_->plan, arriving_->request.plan_id, arriving_->request.tick, 0);
      arriving_.reset();
    }
    for (std::size_t a = 0; a < agents_.size(); ++a) {
      if (!jobs_[a]) continue;
      negotiators_[a]->run(*jobs_[a]);
      jobs_[a].reset();
    }
  }
  throw std::runtime_error("glocal_sim: mission " + mission_.name + " did not end within " + std::to_string(max_ticks) +
                           " ticks");
}

std::string Simulator::resultYaml(double wall_time_s) const {
  glocal_environment::MissionResult result = session_->referee().result();
  result.wall_time_s = wall_time_s;
  return glocal_environment::resultToYaml(mission_, session_->referee().world(), result);
}

}  // namespace glocal_sim
