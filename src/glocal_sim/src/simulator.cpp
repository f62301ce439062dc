#include "glocal_sim/simulator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "glocal_environment/mission_result.h"
#include "glocal_agent/repair_forecast.h"
#include "glocal_planner/mission_planner.h"

namespace glocal_sim {

using glocal_agent::LockAnswer;
using glocal_agent::Reply;

// One agent's view of the rest of the system, in memory: the calls the agent node makes as
// service calls and messages, made here as function calls on the other cores.
class Simulator::Port : public glocal_agent::NegotiationPort {
 public:
  Port(Simulator& sim, int self) : sim_(sim), self_(self), name_(sim.mission_.agents[self].name) {}
  void attach(glocal_agent::Negotiator* negotiator) { negotiator_ = negotiator; }

  LockAnswer lockTask(int task) override {
    return sim_.referee_->lockTask(name_, sim_.mission_.tasks[task].name, true).granted ? LockAnswer::Granted
                                                                                          : LockAnswer::Held;
  }
  LockAnswer lockPlanner() override {
    return sim_.referee_->lockPlanner(name_, true).granted ? LockAnswer::Granted : LockAnswer::Held;
  }
  std::size_t expectedReplies() override { return sim_.agents_[self_]->othersAlive(); }
  Reply ownReply(int task) override { return sim_.agents_[self_]->replyTo(task); }
  void publishHelpRequest(int task, std::uint64_t request_id, std::uint32_t) override {
    // Every live agent but the requester answers at once (a broken agent does not communicate).
    for (std::size_t a = 0; a < sim_.agents_.size(); ++a) {
      const auto& helper = *sim_.agents_[a];
      if (static_cast<int>(a) == self_ || helper.broken()) continue;
      negotiator_->replies().add(request_id, helper.replyTo(task));
    }
  }
  bool assignTask(const std::string& winner, int task, std::uint64_t, std::uint32_t) override {
    auto& core = *sim_.agents_.at(sim_.mission_.agentIndex(winner));
    if (core.broken()) return false;
    core.award(task);
    return true;
  }
  void awardSelf(int task) override { sim_.agents_[self_]->award(task); }
  void publishAllocation(int, std::uint64_t, std::uint32_t, const std::optional<Reply>&) override {}
  bool requestReplan(std::uint32_t tick) override {
    sim_.requestReplan(tick);
    return true;
  }
  void negotiationStarted() override { sim_.agents_[self_]->stateMachine().negotiationStarted(); }
  void negotiationEnded() override { sim_.agents_[self_]->stateMachine().negotiationEnded(); }
  glocal_agent::RepairDecision decideRepair(const glocal_agent::NegotiationJob& job) override {
    return glocal_agent::decideRepair(sim_.strategy_.get(), sim_.mission_, sim_.agents_[self_]->world(), job.pending,
                                      job.failed_agent, job.lost_capability, sim_.dispositions_);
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
      referee_(std::make_unique<glocal_environment::Referee>(mission, config, seed)),
      strategy_(glocal_agent::makeRepairStrategy(config)),
      dispositions_(glocal_agent::teamDispositions(mission, config)) {
  for (std::size_t a = 0; a < mission.agents.size(); ++a) {
    const std::string& name = mission.agents[a].name;
    agents_.push_back(std::make_unique<glocal_agent::AgentCore>(mission, static_cast<int>(a), config.tick_s, timing_,
                                                                dispositions_[a]));
    ports_.push_back(std::make_unique<Port>(*this, static_cast<int>(a)));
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
    agents_[a]->offerPlan(glocal_agent::PlanView{plan_id, requested, effective, plan.assignments.at(a)});
  }
  if (plan_id > 0) referee_->planArrived(plan_id, requested, effective);
}

glocal_environment::AgentReport Simulator::report(int agent, std::uint32_t tick) const {
  const auto& core = *agents_[agent];
  const auto& ex = core.executor();
  glocal_environment::AgentReport r;
  r.agent = agent;
  r.tick = tick;
  r.position = ex.position();
  r.mode = static_cast<std::uint8_t>(core.stateMachine().mode());
  r.current_task = ex.currentTask();
  r.work_done_s = ex.workDone();
  r.allocated.assign(ex.route().begin(), ex.route().end());
  r.completed_now = core.completedNow();
  return r;
}

// What the environment's world_state says, as the agent node reads it.
glocal_agent::WorldView Simulator::worldView(std::uint32_t tick) const {
  const auto& book = referee_->world();
  glocal_agent::WorldView w;
  w.tick = tick;
  w.completed.assign(mission_.tasks.size(), false);
  for (std::size_t t = 0; t < mission_.tasks.size(); ++t) w.completed[t] = book.complete(static_cast<int>(t));
  w.allocated.assign(mission_.agents.size(), {});
  w.broken.assign(mission_.agents.size(), false);
  w.positions.assign(mission_.agents.size(), glocal::Vec2{});
  w.lost.assign(mission_.agents.size(), 0);
  for (std::size_t a = 0; a < mission_.agents.size(); ++a) {
    const auto& latest = book.latest(static_cast<int>(a));
    if (latest) w.allocated[a] = latest->allocated;
    if (latest) w.positions[a] = latest->position;
    w.broken[a] = book.broken(static_cast<int>(a));
    w.lost[a] = book.lost(static_cast<int>(a));
  }
  w.replan_pending = referee_->replanPending();
  w.replan_requested_tick = referee_->replanRequestedTick();
  return w;
}

// What the planner node reads from a world state (glocal_ros::progressFromWorld, no task kept in
// progress: agents have dropped their tasks by then).
glocal::MissionProgress Simulator::progress() const {
  const auto& book = referee_->world();
  glocal::MissionProgress p = glocal::startProgress(mission_);
  for (std::size_t t = 0; t < mission_.tasks.size(); ++t) p.completed[t] = book.complete(static_cast<int>(t));
  for (std::size_t a = 0; a < mission_.agents.size(); ++a) {
    const auto& latest = book.latest(static_cast<int>(a));
    p.agents[a].position = latest ? latest->position : glocal::Vec2{0.0, 0.0};  // as an empty AgentState
    p.agents[a].broken = book.broken(static_cast<int>(a));
    p.agents[a].lost = book.lost(static_cast<int>(a));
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
  std::vector<std::optional<glocal_agent::NegotiationJob>> jobs(agents_.size());
  for (std::uint32_t t = 0; t < max_ticks; ++t) {
    for (std::size_t a = 0; a < agents_.size(); ++a) {
      auto& core = *agents_[a];
      if (core.broken()) continue;
      if (core.tick(t) == glocal_agent::AgentCore::TickStatus::WaitForPlan) {
        throw std::logic_error("glocal_sim: agent " + mission_.agents[a].name + " waits for a plan at tick " +
                               std::to_string(t) + " that was never requested");
      }
      referee_->acceptReport(report(static_cast<int>(a), t));
    }
    if (!referee_->tickReady()) throw std::logic_error("glocal_sim: tick " + std::to_string(t) + " cannot close");
    const glocal_environment::TickOutcome out = referee_->closeTick();
    if (out.finished) return;
    if (out.failed_agent || out.allocation_round) {
      // As the environment node tells them: the victim first, so it stops (or drops what it can
      // no longer do) before anyone negotiates; the tasks named where the paper's rule (the
      // victim's allocation in the world view) does not apply.
      const int victim = out.failed_agent ? *out.failed_agent : -1;
      const std::vector<int>* tasks = out.namesTasks() ? &out.repair_tasks : nullptr;
      std::vector<int> victim_pending;
      if (victim >= 0) victim_pending = agents_[victim]->onFailure(victim, tasks, out.capability);
      for (std::size_t a = 0; a < agents_.size(); ++a) {
        if (agents_[a]->broken()) continue;
        std::vector<int> pending = static_cast<int>(a) == victim ? victim_pending : agents_[a]->onFailure(victim, tasks, out.capability);
        jobs[a] = glocal_agent::NegotiationJob{t, victim, std::move(pending), out.capability};
      }
    }
    const glocal_agent::WorldView world = worldView(t);
    for (auto& core : agents_) {
      if (!core->broken()) core->observeWorld(world);
    }
    // The planner plans from the first world state after the request (the agents stand still).
    if (request_ && t >= request_->tick + 1) computeReplan(t);
    if (arriving_ && t >= arriving_->at_tick) {
      offerPlan(arriving_->plan, arriving_->request.plan_id, arriving_->request.tick, 0);
      arriving_.reset();
    }
    for (std::size_t a = 0; a < agents_.size(); ++a) {
      if (!jobs[a]) continue;
      negotiators_[a]->run(*jobs[a]);
      jobs[a].reset();
    }
  }
  throw std::runtime_error("glocal_sim: mission " + mission_.name + " did not end within " + std::to_string(max_ticks) +
                           " ticks");
}

std::string Simulator::resultYaml(double wall_time_s) const {
  glocal_environment::MissionResult result = referee_->result();
  result.wall_time_s = wall_time_s;
  return glocal_environment::resultToYaml(mission_, referee_->world(), result);
}

}  // namespace glocal_sim
