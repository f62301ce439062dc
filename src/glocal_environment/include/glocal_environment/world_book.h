#pragma once
// The environment's bookkeeping of the world (paper section VI.A): every agent's latest state,
// broken agents, first completion of every task and every execution (repeats included).
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "glocal_core/mission.h"
#include "glocal_core/precedence.h"

namespace glocal_environment {

struct AgentReport {
  int agent = -1;
  std::uint32_t tick = 0;
  glocal::Vec2 position;
  std::uint8_t mode = 0;          // glocal_msgs::AgentState state code
  int current_task = -1;
  double work_done_s = 0.0;       // [s]
  std::vector<int> allocated;     // tasks still to do, current first
  std::vector<int> completed_now;
};

struct Completion {
  int agent = -1;
  std::uint32_t tick = 0;
  // The completer's run at it (the timeline, scripts/plot_run.py): the first tick of the
  // unbroken stretch in which its state had it as current task (travel starts), and the first
  // tick with work done on it. Both are `tick` for a task done within one tick.
  std::uint32_t travel_start_tick = 0;
  std::uint32_t work_start_tick = 0;
};

class WorldBook {
 public:
  explicit WorldBook(const glocal::Mission& mission);

  // Merge one agent's state; returns the completions it reports that break a rule (by an agent
  // without the capability) — these are still counted, the caller reports them.
  std::vector<int> apply(const AgentReport& report);
  void markBroken(int agent);
  // A partial failure: `agent` can no longer do tasks needing `capability` (mission index).
  void loseCapability(int agent, int capability);
  // What the agent can still do: its mission capabilities minus those it lost.
  glocal::CapabilityMask capabilities(int agent) const;
  glocal::CapabilityMask lost(int agent) const { return lost_[agent]; }

  bool broken(int agent) const { return broken_[agent]; }
  std::vector<int> liveAgents() const;
  const std::optional<AgentReport>& latest(int agent) const { return latest_[agent]; }
  bool complete(int task) const { return completion_[task].has_value(); }
  bool allComplete() const { return completed_count_ == completion_.size(); }
  // Every task complete and, when the mission has destination depots, every live agent at one
  // with nothing left to do (docs/design.md §14): the mission is over.
  bool missionDone() const;
  // Per agent: the tick of its latest state from which on it has stood at a depot with nothing to
  // do, if it does now (missions with depots).
  const std::vector<std::optional<std::uint32_t>>& arrivals() const { return arrival_; }
  std::size_t completedCount() const { return completed_count_; }
  std::size_t executions() const { return executions_; }
  const std::vector<std::optional<Completion>>& completions() const { return completion_; }
  // Ticks from the first tick to the last completion, or with depots to the last live agent's
  // arrival at its depot when that is later: that tick + 1.
  std::uint32_t makespanTicks() const;

  // Estimated remaining duration of the current allocation [s]: the longest remaining route of a
  // live agent (from its position at its speed, work already done subtracted, to its depot when
  // the mission has depots).
  double remainingMakespan_s() const;
  // Live agents that are executing (have tasks) and whose loss leaves every unfinished task
  // with another live capable agent — for linked tasks, one that can do all of the unit — in
  // index order.
  std::vector<int> failureCandidates() const;
  // Partial failures: (agent, capability) pairs such that the agent is live and executing, keeps
  // at least one other capability, has a pending task needing it (so there is something to
  // repair), and another live agent has it (so the mission stays feasible); in agent, then
  // capability order.
  std::vector<std::pair<int, int>> partialFailureCandidates() const;
  // Whether every unit of `tasks` (glocal::pendingUnit) has a live agent other than `except` (-1: any) that
  // can do all of it.
  bool othersCanTake(int except, const std::vector<int>& tasks) const;
  // The agent's pending tasks (its latest allocation) that need `capability`, or are linked to
  // one that does (the unit moves whole), in its order.
  std::vector<int> pendingNeeding(int agent, int capability) const;

 private:
  std::vector<bool> completedFlags() const;

  const glocal::Mission& mission_;
  glocal::PrecedenceGroups groups_;
  std::vector<std::optional<std::uint32_t>> arrival_;
  std::vector<std::optional<AgentReport>> latest_;
  std::vector<bool> broken_;
  std::vector<glocal::CapabilityMask> lost_;
  std::vector<std::optional<Completion>> completion_;
  // Per agent: the task its state has had as current since `since`, and since when with work done.
  struct Stretch {
    int task = -1;
    std::uint32_t since = 0;
    std::optional<std::uint32_t> working_since;
  };
  std::vector<Stretch> stretch_;
  std::size_t completed_count_ = 0;
  std::size_t executions_ = 0;
};

}  // namespace glocal_environment
