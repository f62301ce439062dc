#pragma once
// The environment's rules, without ROS (paper section VI): it collects every live agent's state
// of the tick under way, closes the tick when all are in, classifies the last failure's repair,
// schedules failures by eq. 5 from the right re-plan tick t_rp, postpones a failure while a
// global re-plan is pending, gates the deterministic re-plan, serves the task and planner locks
// and keeps the mission result. The environment node only translates messages and calls.
//
// Time model (docs/running.md, "How a run flows": t_rp is tick 0 for the initial plan, the failure tick
// t_f + local_repair_ticks after a local repair, and the tick the new plan takes effect after a
// global re-plan. m_D is the longest remaining route of a live agent [s] over tick_s.
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "glocal_core/mission.h"
#include "glocal_core/replan_timing.h"
#include "glocal_core/run_config.h"
#include "glocal_environment/failure_injector.h"
#include "glocal_environment/lock_table.h"
#include "glocal_environment/mission_result.h"
#include "glocal_environment/world_book.h"

namespace glocal_environment {

// What closing one tick did, for the node to publish.
struct TickOutcome {
  std::uint32_t tick = 0;
  bool finished = false;                          // every task complete: write the result
  std::optional<int> failed_agent;                // injected at this tick: notify everybody
  std::vector<std::pair<int, int>> violations;    // (agent, task) completed without capability
  std::optional<std::uint32_t> scheduled_failure; // a failure tick newly drawn at this tick
  bool replan_delivered = false;                  // the pending re-plan took effect at this tick
  // The failure announced at this tick (with failed_agent) was a real fault: its cause, and the
  // tasks the survivors must repair (every unfinished task no live agent has), in order.
  FailureCause cause = FailureCause::Injected;
  std::vector<int> repair_tasks;
  // A partial failure (environment/failure_kind): failed_agent lost `capability` and stays in
  // the mission; repair_tasks are its pending tasks that need it.
  FailureExtent kind = FailureExtent::Full;
  int capability = -1;
  // Approach agents (docs/design.md §11): no failure, but an allocation round — every live agent
  // negotiates repair_tasks (at tick 0 every task; later the tasks a round left unplaced).
  bool allocation_round = false;
  // Whether the notices name the tasks to negotiate (repair_tasks): always, except for the
  // paper's injected full failure, where every agent takes the victim's allocation from its
  // own world view.
  bool namesTasks() const {
    return cause != FailureCause::Injected || kind == FailureExtent::Partial || allocation_round;
  }
  std::string aborted;                            // with finished: why the mission had to stop
};

class Referee {
 public:
  // `config` holds the run-wide and environment/ parameters, validated.
  Referee(const glocal::Mission& mission, const glocal::RunConfig& config, std::uint64_t seed);

  // An agent's state. Ignored (false) when the agent is broken or the state is not of the tick
  // being collected.
  bool acceptReport(AgentReport report);
  // Every live agent has reported the tick, and (deterministic model) a re-plan due at this
  // tick has arrived.
  bool tickReady() const;
  // Closes the tick being collected; call only when tickReady().
  TickOutcome closeTick();

  // A real fault (docs/faults.md: `agent` stopped taking part — its process died or it went
  // silent. From now on it is broken as after an injected failure: the tick no longer waits for
  // it, its reports are ignored, its task locks are free. The failure is announced at the next
  // closed tick with no re-plan pending (one failure per tick, before any injected one), with
  // every unfinished task no live agent holds as the tasks to repair. False when the agent was
  // already broken.
  bool agentLeft(int agent, FailureCause cause);
  // motion: navigation (docs/robots.md) — `agent`'s navigation could not reach `task` (its goal
  // was aborted or rejected): the robot dropped it and stays in the mission. Announced like a
  // partial failure (kind blocked, cause navigation) at the next closed tick with no round open
  // and no re-plan pending, after any real fault: every live agent is told, and the others
  // negotiate the task, which `agent` no longer takes. Not announced when another live agent
  // holds the task by then (a re-plan placed it). The mission is aborted when every live agent
  // that could take the task has found it blocked. `tick`: the agent's tick that found it (a
  // report sent again is taken once). False when the agent is out, the task out of range or
  // complete, or this report was taken already.
  bool taskBlocked(int agent, int task, std::uint32_t tick);
  // The agent that held the planner lock died before its plan arrived: the re-plan it requested
  // (at the returned tick) may never have reached the planner, so the environment asks for it.
  // Returns the request tick once, then nothing.
  std::optional<std::uint32_t> takeOrphanedReplan();
  // The mission cannot go on (a re-plan never served); the next closeTick finishes it.
  void abort(const std::string& why);

  // Wall time (system `time: wall`, docs/design.md §16): a negotiation round may outlast its
  // tick, since the clock does not wait for it. The round announced at a tick is open until every
  // agent told of it has reported its negotiation over or left; meanwhile the rules that end a
  // round wait — its task locks stay, its repair is not classified, no allocation round is
  // checked and no failure is announced — while ticks close and re-plans take effect as usual.
  // Lockstep needs none of this: the clock held the next tick until the round was over.
  // The agents the notice of `tick` reached (until this call: every live agent).
  void roundTold(std::uint32_t tick, const std::vector<int>& told);
  // `agent` reported its negotiation of the round of `tick` over; false when that is not the
  // open round (or not wall time).
  bool roundReported(int agent, std::uint32_t tick);
  bool roundOpen() const;

  // The planner published a re-plan; false (ignored) unless it answers the pending request.
  bool planArrived(std::uint64_t plan_id, std::uint32_t requested_tick, std::uint32_t effective_tick);

  LockResult lockTask(const std::string& agent, const std::string& task, bool acquire);
  // Acquiring a free planner lock starts a global re-plan from the last closed tick and counts
  // it (and credits the open failure to the planner); the lock is released when the plan
  // takes effect.
  LockResult lockPlanner(const std::string& agent, bool acquire);

  // The result so far (makespan set when finished).
  const MissionResult& result() const { return result_; }
  const WorldBook& world() const { return world_; }
  const LockTable& locks() const { return locks_; }
  std::uint32_t collectingTick() const { return current_tick_; }
  std::uint32_t lastClosedTick() const { return last_closed_tick_; }
  bool replanPending() const { return replan_pending_; }
  bool planIn() const { return replan_effective_.has_value(); }  // the pending re-plan's plan arrived
  std::uint32_t replanRequestedTick() const { return replan_requested_tick_; }
  std::optional<std::uint32_t> nextFailureTick() const { return injector_.nextTick(); }
  // Live agents whose state of the collecting tick is missing (for the stall watchdog's log).
  std::vector<int> missingReports() const;
  int failuresPlanned() const { return injector_.planned(); }
  int failuresInjected() const { return injector_.injected(); }

 private:
  // The steps of closeTick, in order.
  void classifyLastRound(std::uint32_t t);
  void openRound(std::uint32_t t);  // wall time: a round was announced at t
  void deliverReplan(std::uint32_t t, TickOutcome& out);
  void scheduleFailure(std::uint32_t t, TickOutcome& out);
  void injectFailure(std::uint32_t t, TickOutcome& out);
  void announceFault(std::uint32_t t, TickOutcome& out);
  void announceBlocked(std::uint32_t t, TickOutcome& out);
  void finishAborted(TickOutcome& out);  // the mission ends here, with abort_ as the reason
  std::vector<int> orphanTasks(int dead) const;
  bool partialFailure(std::uint32_t t, TickOutcome& out);
  void allocationRound(std::uint32_t t, TickOutcome& out);

  const glocal::Mission& mission_;
  glocal::RunConfig config_;
  WorldBook world_;
  FailureInjector injector_;
  glocal::ReplanTiming timing_;
  LockTable locks_;
  MissionResult result_;

  std::uint32_t current_tick_ = 0;                 // tick whose states are being collected
  std::uint32_t last_closed_tick_ = 0;
  std::map<int, AgentReport> reports_;             // states of current_tick_ so far
  std::optional<std::uint32_t> reschedule_at_{0};  // tick at which to schedule the next failure
  std::optional<std::size_t> open_failure_;        // index into result_.failures, until classified
  bool replan_pending_ = false;
  std::uint32_t replan_requested_tick_ = 0;
  std::optional<std::uint32_t> replan_effective_;  // the plan answering the request has arrived
  struct Fault {
    int agent;
    FailureCause cause;
    std::uint32_t detected_tick;
  };
  std::vector<Fault> faults_;                      // real faults not yet announced, in order
  struct Blocked {
    int agent;
    int task;
    std::uint32_t detected_tick;
  };
  std::vector<Blocked> blocked_;                                   // tasks a robot could not reach, not yet announced
  std::set<std::tuple<int, int, std::uint32_t>> blocked_reports_;  // (agent, task, tick) taken
  std::set<std::pair<int, int>> blocked_pairs_;                    // (agent, task) ever blocked
  bool replan_orphaned_ = false;                   // its requester died before the plan came
  // Approach agents: the tick whose closing checks that the last round placed every task, and
  // the tasks of that round (a round that places none of them cannot be retried usefully).
  std::optional<std::uint32_t> round_check_at_;
  std::vector<int> round_tasks_;
  int fruitless_rounds_ = 0;                       // rounds in a row that placed none of their tasks
  bool allocated_ = false;                         // the initial allocation round succeeded
  std::string abort_;
  // Wall time: the round under way (roundOpen), whom it awaits and who has reported it over.
  bool wall_ = false;
  std::optional<std::uint32_t> round_tick_;
  std::set<int> round_told_;
  std::set<int> round_reported_;
};

}  // namespace glocal_environment
