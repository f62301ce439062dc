#pragma once
// One agent's orchestration, without ROS (docs/design.md §2, steps 3-5): the AgentCore behind
// one lock, with the sequencing around it that the agent node and glocal_sim share — a tick runs
// only from the world state before it and waits for a due plan; a failure notice becomes a
// negotiation once its tick's world state is in; an agent the environment declared failed
// leaves; the clock is told when a notified tick needs nothing negotiated; the state to send
// again while a lossy link has not confirmed it. The caller's port publishes and queues.
//
// Threads: the inputs (plan, tick, world, notice, award, replyTo) come from one thread (the
// node's spinner); the negotiation helpers (expectedReplies ... decideRepair) may be called from
// another (the node's worker) at the same time.
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "glocal_agent/agent_core.h"
#include "glocal_agent/negotiator.h"
#include "glocal_agent/repair_strategy.h"
#include "glocal_core/mission.h"
#include "glocal_core/run_config.h"

namespace glocal_agent {

// This agent's state of one tick, as it reports it.
struct StateReport {
  std::uint32_t tick = 0;
  glocal::Vec2 position;
  Mode mode = Mode::Idle;
  int current_task = -1;
  double work_done_s = 0.0;    // [s]
  std::vector<int> allocated;  // tasks still to do, current first
  std::vector<int> completed_now;
  // motion: navigation: tasks whose goal failed in this tick, and where the robot must drive now.
  std::vector<int> blocked_now;
  std::optional<glocal::Vec2> goal;
};

// A failure notice (notify_failure) as the agent takes it.
struct Notice {
  std::uint32_t tick = 0;
  int failed_agent = -1;     // -1: an allocation round (approach agents)
  bool real = false;         // a crash or hang, not an injected failure
  int lost_capability = -1;  // >= 0: a partial failure
  bool blocked = false;      // failed_agent's navigation could not reach `tasks`: it stays
  std::vector<int> tasks;    // the tasks the environment names (see AgentSession::notice)
};

class AgentSessionPort {
 public:
  virtual ~AgentSessionPort() = default;
  virtual void publishState(const StateReport& state) = 0;
  // This agent's barrier report of `tick`: UPDATE, or LEAVING when it left the mission.
  virtual void report(std::uint32_t tick, bool leaving) = 0;
  // A negotiation to run (off the inputs' thread); its end reports the tick.
  virtual void negotiate(NegotiationJob job) = 0;
  // motion: navigation — what the robot's navigation says now; none: the agent moves itself.
  virtual std::optional<NavigationSample> navigation() { return std::nullopt; }
  // This agent is out of the mission (it failed, or was declared failed): its robot stops.
  virtual void halt() {}
};

class AgentSession {
 public:
  // `run`: every run and agent/ parameter, validated; `keep_last_state`: remember the last state
  // sent, to send again (message loss); `lookahead`: the planner prediction of replan_strategy
  // lookahead (required by it, may be shared by the sessions of one process).
  AgentSession(const glocal::Mission& mission, int self, const glocal::RunConfig& run, AgentSessionPort& port,
               bool keep_last_state = false, std::shared_ptr<const PlannerLookahead> lookahead = nullptr);

  void plan(PlanView plan);
  void tick(std::uint32_t t);
  // False when not taken: already seen (a re-sent world state), or this agent has left.
  bool world(const WorldView& world);
  // A failure notice or allocation round; false when it names what this mission does not have.
  // The tasks are taken as named for a real fault (the failed agent's allocation may have changed
  // after its last report), a partial failure and an allocation round; for an injected full
  // failure (the paper's rule) from this agent's own world view.
  bool notice(const Notice& n);
  // assign_task: this agent won `task` (false: it cannot take it).
  bool award(int task);
  // Its reply to a help request for `task`; nothing from a broken agent.
  std::optional<Reply> replyTo(int task);

  bool left() const { return left_; }
  bool waitingForPlan() const { return waiting_tick_.has_value(); }
  long long lastWorldTick() const { return last_world_tick_; }
  // The last state sent while the world state of its tick has not come (keep_last_state only).
  std::optional<StateReport> unconfirmedState() const;

  // For the negotiator's port (any thread).
  std::size_t expectedReplies();
  Reply ownReply(int task);
  void awardSelf(int task);
  void negotiationStarted();
  void negotiationEnded();
  RepairDecision decideRepair(const NegotiationJob& job);

  int self() const { return self_; }

 private:
  void runTick(std::uint32_t t);

  const glocal::Mission& mission_;
  int self_;
  AgentSessionPort& port_;
  bool keep_last_state_;
  std::unique_ptr<RepairStrategy> strategy_;  // glocal, adaptive: repair locally or call the planner
  std::shared_ptr<const PlannerLookahead> lookahead_;  // replan_strategy lookahead only
  std::uint64_t latest_plan_id_ = 0;                   // of the plans offered: the planner's next is this + 1
  std::vector<double> dispositions_;          // every agent's w_i(t), for the strategy's forecast
  std::mutex core_mutex_;
  std::unique_ptr<AgentCore> core_;  // guarded by core_mutex_
  // The inputs' thread only:
  long long last_world_tick_ = -1;             // latest world state taken
  long long last_tick_ = -1;                   // latest tick taken
  std::optional<std::uint32_t> waiting_tick_;  // a tick deferred until its plan arrives
  // A tick that came before the world state of the tick before it (the clock's tick and the
  // environment's world state travel on different links): run when that world state is in.
  std::optional<std::uint32_t> early_tick_;
  std::optional<NegotiationJob> job_;  // negotiation queued by a failure notice
  // Tick of the last failure notice or allocation round told: only in such a tick does the clock
  // wait for this agent's report (glocal_clock/tick_barrier.h).
  long long notified_tick_ = -1;
  bool left_ = false;
  std::optional<StateReport> last_state_;
};

}  // namespace glocal_agent
