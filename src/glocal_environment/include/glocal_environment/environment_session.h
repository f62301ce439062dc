#pragma once
// The environment's orchestration, without ROS (docs/design.md §2, step 4 and §10): the Referee
// behind one lock, with what the node and glocal_sim both need around it — when a tick closes,
// who is told of a failure and in what order, what world state t says, when the start is
// reached, when the run has stalled, who left before the start, and the one end of the mission.
// The environment node translates messages into these calls and owns the threads; glocal_sim
// calls them in one thread. Every method is safe to call from any thread; times are the
// caller's clock in seconds (the node's wall clock, a test's numbers).
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "glocal_core/mission.h"
#include "glocal_core/run_config.h"
#include "glocal_environment/referee.h"
#include "glocal_environment/session_journal.h"

namespace glocal_environment {

// World state t as the environment publishes it.
struct WorldSnapshot {
  struct Agent {
    std::optional<AgentReport> latest;  // its latest state (none before its first)
    bool broken = false;
    glocal::CapabilityMask lost = 0;  // capabilities lost in partial failures
  };
  std::uint32_t tick = 0;
  std::vector<Agent> agents;    // by mission index
  std::vector<bool> completed;  // by task index
  bool replan_pending = false;
  std::uint32_t replan_requested_tick = 0;
};

// An agent that stopped taking part, as the session took it.
struct Departure {
  std::uint32_t tick = 0;                        // the tick being collected when it left
  bool before_start = false;                     // before tick 0 closed
  std::vector<std::string> gone_before_start;    // every agent gone before the start, in order
  std::optional<std::uint32_t> orphaned_replan;  // the re-plan it requested and never saw served
};

// The clock's barrier as the environment left it: the last closed tick and the agents its notice
// reached that have not left since. A clock that respawned resumes from it (tick_state).
struct BarrierState {
  std::uint32_t tick = 0;
  std::vector<std::string> awaited;
};

// What a respawned environment continues from (EnvironmentSession::replay).
struct Resumption {
  std::size_t entries = 0;                 // journal entries replayed
  std::optional<TickOutcome> unannounced;  // the last closed tick, if its announcement never went out
  std::optional<MissionResult> result;     // the mission had ended: its result
  // A re-plan whose requester died before its plan came, still unserved: to follow up again.
  std::optional<std::uint32_t> orphaned_replan;
};

// The stall watchdog's finding: nothing progressed for stall_timeout_s.
struct Stall {
  double idle_s = 0.0;
  std::uint32_t tick = 0;    // the tick being collected
  std::vector<int> missing;  // live agents whose state of that tick is missing
  bool ready = false;        // every node had connected
  // The agents waited for ("none" when every state is in), and the result's `aborted:` text.
  std::string waitingFor(const glocal::Mission& mission) const;
  std::string why(const glocal::Mission& mission) const;
};

class EnvironmentSession {
 public:
  // `config` holds the run-wide and environment/ parameters, validated; `now_s` starts the
  // stall clock.
  EnvironmentSession(const glocal::Mission& mission, const glocal::RunConfig& config, std::uint64_t seed, double now_s);

  // Inputs. Each returns whether it was taken; after the end nothing is. A report with a number
  // that is not finite, a negative work time, an unknown state code or a task out of range is
  // refused; so is a lock asked in the name of an agent not in the mission, or already out of it,
  // or for a task not in the mission (not granted, no holder named, nothing changes).
  bool acceptReport(AgentReport report);
  bool planArrived(std::uint64_t plan_id, std::uint32_t requested_tick, std::uint32_t effective_tick);
  LockResult lockTask(const std::string& agent, const std::string& task, bool acquire);
  struct PlannerLock {
    LockResult result;
    bool started_replan = false;  // this call started a global re-plan
    std::uint32_t tick = 0;       // the re-plan's request tick
  };
  PlannerLock lockPlanner(const std::string& agent, bool acquire);
  // motion: navigation: `agent`'s navigation could not reach `task` (Referee::taskBlocked).
  bool taskBlocked(int agent, int task, std::uint32_t tick);
  // Wall time: `agent` reported its negotiation of the round of `tick` over (Referee::roundReported).
  bool roundReported(int agent, std::uint32_t tick);
  // A real fault; nothing when the agent was already out (or the mission is over).
  std::optional<Departure> agentLeft(int agent, FailureCause cause);
  // The re-plan of `tick` was never served: the mission is aborted (true) unless it has been
  // served meanwhile or the mission is over.
  bool abortUnservedReplan(std::uint32_t tick);

  // Closes the tick under way when it can (every live agent in, a due re-plan arrived): the
  // outcome to announce, else nothing. A close is progress for the stall clock.
  std::optional<TickOutcome> closeTick(double now_s);

  // The journal (glocal_environment/session_journal.h): from now on every input taken, tick
  // closed and announced and the end go to `sink`, one line each, in the order taken (called
  // with the session's lock held).
  void journalTo(std::function<void(const std::string&)> sink);
  // A respawn: the previous life's journal entries, in order, into this fresh session (before
  // journalTo and any input). Throws std::invalid_argument naming the entry that is malformed
  // or that this session does not take as its predecessor did (another mission or parameters).
  Resumption replay(const std::vector<std::string>& entries, double now_s);

  // Every node connected: the start may come.
  void markReady();
  bool ready() const;
  bool ticking() const { return ticking_; }          // tick 0 has closed
  std::vector<bool> brokenAgents() const;            // by mission index: out of the mission
  std::vector<std::string> goneBeforeStart() const;  // agents that left before tick 0, in order
  int plannerStarts() const;                         // initial plans (id 0) seen: a respawn adds one

  // Nothing progressed for stall_timeout_s: why. Before tick 0, waiting for the planner (the
  // node itself — `waiting_for_planner_only` — or its initial plan) is no stall.
  std::optional<Stall> stalled(double now_s, bool waiting_for_planner_only);

  // Who is told of the failure or allocation round of `out`, in order (paper section VI.A): the
  // victim first — unless it is really gone (a dead or hung process is asked nothing) — then
  // every other live agent by index. A partial victim is live: first, and once only.
  std::vector<int> noticeOrder(const TickOutcome& out) const;
  // Tick `tick` was announced: its report awaits `told`. Nothing before the first one.
  void announced(std::uint32_t tick, const std::vector<std::string>& told);
  std::optional<BarrierState> barrierState() const;
  // How a notice went to one agent: answered; sent but not answered in time (it may have it: a
  // hung agent is found by the liveness check); or never sent (the call failed).
  enum class Delivery { Answered, Unanswered, Failed };
  // Tells the agents of noticeOrder(out) in turn through `tell`, until the mission ends (the
  // watchdog may end it meanwhile). Returns the agents the notice may have reached: only they
  // know of it, so only their reports are awaited.
  std::vector<int> tellInOrder(const TickOutcome& out, const std::function<Delivery(int agent)>& tell) const;
  // The log line of that notice.
  std::string noticeLine(const TickOutcome& out) const;
  WorldSnapshot snapshot(std::uint32_t tick) const;

  // The end. The first call finishes the mission (every input refused from now on) and returns
  // its result, with `wall_time_s`; later calls return nothing. `stop` ends it without a result
  // (the watchdog gave up).
  std::optional<MissionResult> finish(double wall_time_s);
  // The mission ends before every task is done (the run stalled, or it is being shut down): the
  // result so far — completions, failures and re-plans up to the last closed tick — with
  // `aborted` = `why`; nothing when it had already ended.
  std::optional<MissionResult> finishEarly(double wall_time_s, const std::string& why);
  // The same for a shutdown (roslaunch, a signal): `aborted` = `cause` (what died, or empty)
  // + "shut down before the end, while tick N was being collected", N read under the same lock.
  std::optional<MissionResult> finishShutDown(double wall_time_s, const std::string& cause);
  void stop();
  bool finished() const { return finished_; }
  // The rules' state, to read without the lock: once finished (nothing changes it then), or
  // where no other thread calls in (glocal_sim, tests).
  const Referee& referee() const { return referee_; }

  // For a follow-up of a re-plan (glocal::ReplanPort): wait up to `timeout_s` until the pending
  // re-plan's plan is in (true), the planner restarted since `starts_at_request`, or the end.
  bool awaitPlan(int starts_at_request, double timeout_s);
  // Wait `seconds` unless the mission ends; true when the re-plan is still awaited after it.
  bool pause(double seconds);

  const glocal::Mission& mission() const { return mission_; }

 private:
  // why: ended early; shut_down: by a shutdown (finishShutDown)
  std::optional<MissionResult> end(double wall_time_s, const std::string* why, bool shut_down = false);
  bool awaitingPlan() const;  // with mutex_ held
  bool mayLock(const std::string& agent) const;  // with mutex_ held: a live mission agent
  bool validReport(const AgentReport& report) const;
  void journal(const JournalEntry& entry);  // with mutex_ held
  void replayOne(const JournalEntry& entry, double now_s, Resumption& out);
  static constexpr std::uint8_t kMaxMode = 4;  // glocal_msgs::AgentState::BROKEN

  const glocal::Mission& mission_;
  glocal::RunConfig config_;
  mutable std::mutex mutex_;
  std::condition_variable plan_cv_;             // with mutex_: a plan arrived, or the end
  Referee referee_;                             // guarded by mutex_
  double last_progress_s_ = 0.0;                // guarded by mutex_
  bool ready_ = false;                          // guarded by mutex_
  int planner_starts_ = 0;                      // guarded by mutex_
  std::vector<std::string> gone_before_start_;  // guarded by mutex_
  std::optional<BarrierState> barrier_;         // guarded by mutex_
  std::function<void(const std::string&)> journal_;  // guarded by mutex_; empty: none
  std::atomic<bool> ticking_{false};
  std::atomic<bool> finished_{false};
};

}  // namespace glocal_environment
