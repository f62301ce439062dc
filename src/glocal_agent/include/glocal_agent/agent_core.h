#pragma once
// Everything one agent decides, without ROS: following its plan tick by tick, dropping tasks
// known to be done, idling while a re-plan is pending, adopting new plans at the right tick,
// the failed agent's pending tasks, its own willingness replies, and taking won tasks.
#include <cstdint>
#include <optional>
#include <vector>

#include "glocal_agent/agent_state_machine.h"
#include "glocal_agent/route_executor.h"
#include "glocal_agent/willingness.h"
#include "glocal_core/mission.h"
#include "glocal_core/precedence.h"
#include "glocal_core/replan_timing.h"

namespace glocal_agent {

// What the agent knows of the world: the environment's latest broadcast.
struct WorldView {
  std::uint32_t tick = 0;
  std::vector<bool> completed;                // per mission task
  std::vector<std::vector<int>> allocated;    // per mission agent, tasks in order
  std::vector<bool> broken;                   // per mission agent
  std::vector<glocal::Vec2> positions;        // per mission agent, as of its latest state
  std::vector<glocal::CapabilityMask> lost;   // per mission agent: capabilities lost in partial failures
  bool replan_pending = false;
  std::uint32_t replan_requested_tick = 0;
};

struct PlanView {
  std::uint64_t plan_id = 0;
  std::uint32_t requested_tick = 0;
  std::uint32_t effective_tick = 0;  // 0 = on arrival
  std::vector<int> tasks;            // this agent's tasks in order
};

using glocal::ReplanTiming;

// Tick t is run from world state t - 1 (docs/design.md §2, step 3). The clock's tick and the
// environment's world state travel on different links, and the clock no longer waits for every
// agent to have the world state (glocal_clock/tick_barrier.h): a tick that arrives first waits.
// `last_world_tick` is -1 before the first world state.
inline bool tickRunnable(std::uint32_t tick, long long last_world_tick) {
  return static_cast<long long>(tick) <= last_world_tick + 1;
}

// How a won task joins the route and what replies are computed from (agent/won_task_insertion,
// agent/reply_state): the defaults are the system's rules, the others its ablations.
struct NegotiationRules {
  glocal::WonTaskInsertion insertion = glocal::WonTaskInsertion::Cheapest;
  glocal::ReplyState replies = glocal::ReplyState::Snapshot;
  static NegotiationRules of(const glocal::RunConfig& run) { return {run.won_task_insertion, run.reply_state}; }
};

class AgentCore {
 public:
  // `disposition` is w_i(t), the agent's general willingness in [-1, 1] (0 in the paper).
  AgentCore(const glocal::Mission& mission, int self, double tick_s, ReplanTiming timing, double disposition = 0.0,
            NegotiationRules rules = {});

  void observeWorld(const WorldView& world);
  void offerPlan(PlanView plan);

  enum class TickStatus { Done, WaitForPlan };
  // Runs tick `t`: may return WaitForPlan (deterministic model, the re-plan is due but has not
  // arrived); call again when it has.
  // `nav` (motion: navigation): the robot's navigation moves it, not this model
  // (RouteExecutor::advanceNavigated); a task whose goal failed is blocked for this agent from
  // then on.
  TickStatus tick(std::uint32_t t, const std::optional<NavigationSample>& nav = std::nullopt);
  const std::vector<int>& completedNow() const { return completed_now_; }
  // motion: navigation: the tasks blocked in the last tick, and where the robot must drive now.
  const std::vector<int>& blockedNow() const { return blocked_now_; }
  const std::optional<glocal::Vec2>& goal() const { return goal_; }

  // A failure notice: returns the failed agent's pending tasks (its allocation minus those known
  // complete) and freezes the snapshot replies are computed from until the next tick, so every
  // reply of this negotiation round is independent of the order in which tasks get awarded
  // (with reply_state live, the ablation, replies add the tasks won so far in the round).
  // `tasks`, when given (a real fault: the environment names them), replaces the failed agent's
  // allocation as this agent's world view has it.
  // `lost_capability` >= 0: a partial failure — the failed agent lost that capability and stays in
  // the mission; `tasks` are its pending tasks that need it. The failed agent itself drops them
  // and, like every other live agent, negotiates them.
  // `failed_agent` < 0 (approach agents): an allocation round over `tasks`, nobody failed.
  // Tasks linked by precedence are negotiated as one unit (docs/design.md §14): what this returns
  // is one task per unit, its head (glocal::unitHeads); a task alone is its own unit.
  // `blocked` (motion: navigation): `failed_agent` could not reach `tasks` and stays in the
  // mission; everybody (it too) negotiates them.
  std::vector<int> onFailure(int failed_agent, const std::vector<int>* tasks = nullptr, int lost_capability = -1,
                             bool blocked = false);
  // The reply to a help request for `task`'s unit: unwilling without every capability the unit
  // needs, or when this robot's navigation could not reach one of its tasks; the utility is the
  // head's.
  Reply replyTo(int task) const;
  // The unit a help request for `task` moves: its group's tasks not known to be complete.
  std::vector<int> unitOf(int task) const { return glocal::pendingUnit(groups_, task, world_.completed); }
  // Replies a help request of this agent should get: the other agents not known to be broken.
  std::size_t othersAlive() const;
  // A task (a unit's head) this agent won; its unit joins the route at the start of the next tick
  // (in task order, a unit's tasks in their order).
  void award(int task);

  AgentStateMachine& stateMachine() { return machine_; }
  const AgentStateMachine& stateMachine() const { return machine_; }
  const RouteExecutor& executor() const { return executor_; }
  const WorldView& world() const { return world_; }
  bool broken() const { return machine_.mode() == Mode::Broken; }
  glocal::CapabilityMask capabilities() const { return capabilities_; }
  const NegotiationRules& rules() const { return rules_; }
  int self() const { return self_; }

 private:
  bool replanPendingForMe() const;
  // A partial failure: drop `lost` and every task of the route (or won) that needs it.
  void loseCapabilities(glocal::CapabilityMask lost);
  void refreshMode();

  const glocal::Mission& mission_;
  glocal::PrecedenceGroups groups_;  // the mission's linked tasks
  int self_;
  double tick_s_;
  ReplanTiming timing_;
  double disposition_;
  NegotiationRules rules_;
  glocal::CapabilityMask capabilities_;          // the mission's, minus those lost in partial failures
  RouteExecutor executor_;
  AgentStateMachine machine_;
  WorldView world_;
  std::optional<PlanView> plan_;                 // latest plan not yet adopted
  long long adopted_request_tick_ = -1;          // requested_tick of the last adopted re-plan
  bool initial_adopted_ = false;
  std::vector<int> won_;
  std::vector<int> completed_now_;
  std::vector<int> blocked_now_;
  std::vector<bool> blocked_;         // by task: this robot's navigation could not reach it
  std::optional<glocal::Vec2> goal_;  // motion: navigation, after the last tick
  // Reply snapshot of the current negotiation round.
  bool snapshot_active_ = false;
  glocal::Vec2 snapshot_position_;
  std::vector<glocal::Vec2> snapshot_allocated_;
};

}  // namespace glocal_agent
