#pragma once
// The help-request protocol of one agent after a failure notice (paper sections IV.C and VI.B),
// without ROS: for each of the failed agent's pending tasks, race for the task's lock, publish a
// help request, collect the willingness replies (ReplyPolicy, t_w), choose the winner (itself
// included when capable), award the task, publish the outcome; one failed negotiation makes the
// negotiator lock the planner and request a global re-plan. Under the planner-only approach the
// agent only tries the planner lock and, holding it, requests the re-plan.
//
// Everything that talks to the rest of the system goes through NegotiationPort, which the ROS
// node implements over services and topics and the tests implement in memory.
#include <cstdint>
#include <optional>
#include <vector>

#include "glocal_agent/repair_strategy.h"
#include "glocal_agent/reply_collector.h"
#include "glocal_agent/willingness.h"
#include "glocal_core/run_config.h"

namespace glocal_agent {

// What a failure notice asks of this agent: negotiate `pending` (the failed agent's pending
// tasks, mission task indices) during tick `tick`.
struct NegotiationJob {
  std::uint32_t tick = 0;
  int failed_agent = -1;         // -1: an allocation round (approach agents), nobody failed
  std::vector<int> pending;
  int lost_capability = -1;      // a partial failure: the capability failed_agent lost
  bool blocked = false;          // failed_agent's navigation could not reach `pending`: it stays
};

enum class LockAnswer {
  Granted,  // this agent holds the lock
  Held,     // somebody else does
  Error,    // the lock service could not be reached
};

class NegotiationPort {
 public:
  virtual ~NegotiationPort() = default;
  // The environment's locks (acquire only: task locks lapse at the next tick, the planner lock
  // when the new plan arrives).
  virtual LockAnswer lockTask(int task) = 0;
  virtual LockAnswer lockPlanner() = 0;
  // Replies a help request for `task` should get: the live agents other than this one.
  virtual std::size_t expectedReplies() = 0;
  // This agent's own willingness and utility for `task`.
  virtual Reply ownReply(int task) = 0;
  // Broadcast the help request `request_id`; replies come back through ReplyCollector::add.
  virtual void publishHelpRequest(int task, std::uint64_t request_id, std::uint32_t tick) = 0;
  // Award `task` to another agent; false when it refused or could not be reached.
  virtual bool assignTask(const std::string& winner, int task, std::uint64_t request_id, std::uint32_t tick) = 0;
  // This agent won `task` itself.
  virtual void awardSelf(int task) = 0;
  // The outcome of one negotiation (no winner: it failed).
  virtual void publishAllocation(int task, std::uint64_t request_id, std::uint32_t tick,
                                 const std::optional<Reply>& winner) = 0;
  // Ask the planner for a global re-plan from tick `tick`; false when refused or unreachable.
  virtual bool requestReplan(std::uint32_t tick) = 0;
  // The agent's state machine enters / leaves its interact state.
  virtual void negotiationStarted() = 0;
  virtual void negotiationEnded() = 0;
  // Approach adaptive: repair `job` locally or call the planner at once (the run's
  // RepairStrategy on the forecast of the round from this tick's world state).
  virtual RepairDecision decideRepair(const NegotiationJob&) { return RepairDecision::Local; }
};

struct NegotiatorConfig {
  bool glocal = true;                        // false: planner-only approach
  bool planner_fallback = true;              // false (approach agents): a failed round never calls the planner
  ReplyPolicy reply_policy = ReplyPolicy::All;
  std::uint64_t seed = 0;                    // first_seeded: the run seed
  double seeded_reply_delay_s = 0.01;        // first_seeded: the model's delays [s, model]
  double seeded_check_s = 0.005;
  double reply_timeout_s = 5.0;              // t_w [s, wall]
  double resend_s = 0.0;                     // > 0: an unanswered help request goes again this often
  std::string self;                          // this agent's mission name
  std::uint32_t request_tag = 0;             // keeps request ids of different agents apart

  // The one place a run's parameters become an agent's negotiation settings (the agent node and
  // glocal_sim alike): agent `self`, index `index` in the mission, run seed `seed`.
  static NegotiatorConfig of(const glocal::RunConfig& run, const std::string& self, int index, std::uint64_t seed);
};

// What one job did, for the caller's log and for tests.
struct NegotiationSummary {
  std::vector<int> won_by_self;       // tasks this agent awarded itself
  std::vector<int> assigned;          // tasks awarded to another agent (accepted)
  std::vector<int> failed;            // tasks left without a winner
  std::vector<int> skipped;           // tasks whose lock another agent held
  std::vector<int> timed_out;         // tasks decided after t_w with fewer replies than expected
  bool replan_requested = false;      // this agent held the planner lock and asked for a re-plan
  bool replan_accepted = false;       // ... and the planner accepted (false: down; follow up)
  bool planner_locked_by_other = false;
  bool planner_by_strategy = false;   // adaptive: the strategy sent this failure to the planner at once
};

class Negotiator {
 public:
  Negotiator(NegotiatorConfig config, NegotiationPort& port);

  // Runs one job to its end on the caller's thread (the node's worker). Replies reach it through
  // replies().add() from another thread.
  NegotiationSummary run(const NegotiationJob& job);
  ReplyCollector& replies() { return replies_; }

 private:
  void negotiateTask(const NegotiationJob& job, int task, NegotiationSummary& summary);
  void callPlanner(std::uint32_t tick, NegotiationSummary& summary);

  NegotiatorConfig config_;
  NegotiationPort& port_;
  ReplyCollector replies_;
};

}  // namespace glocal_agent
