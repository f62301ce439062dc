#include "glocal_agent/negotiator.h"

#include "glocal_agent/seeded_replies.h"

namespace glocal_agent {

NegotiatorConfig NegotiatorConfig::of(const glocal::RunConfig& run, const std::string& self, int index,
                                      std::uint64_t seed) {
  NegotiatorConfig n;
  n.glocal = run.approach != glocal::Approach::Planner;
  n.planner_fallback = run.approach != glocal::Approach::Agents;
  n.reply_policy = run.reply_policy;
  n.seed = seed;
  n.seeded_reply_delay_s = run.seeded_reply_delay_s;
  n.seeded_check_s = run.seeded_check_s;
  n.reply_timeout_s = run.reply_timeout_s;
  // A help request goes again until every reply is in (docs/faults.md): often under message
  // loss, now and then otherwise (a relay that respawned lost it, or its replies).
  n.resend_s = run.message_loss > 0 ? run.resend_s : run.help_resend_s;
  n.self = self;
  n.request_tag = static_cast<std::uint32_t>(index + 1);
  return n;
}

Negotiator::Negotiator(NegotiatorConfig config, NegotiationPort& port) : config_(std::move(config)), port_(port) {}

NegotiationSummary Negotiator::run(const NegotiationJob& job) {
  NegotiationSummary summary;
  if (job.pending.empty()) return summary;
  if (!config_.glocal) {
    callPlanner(job.tick, summary);  // planner approach: no negotiation, the lock holder re-plans
    return summary;
  }
  if (port_.decideRepair(job) == RepairDecision::Planner) {
    summary.planner_by_strategy = true;  // adaptive: a local repair is predicted not to pay off
    callPlanner(job.tick, summary);
    return summary;
  }
  port_.negotiationStarted();
  for (int task : job.pending) {
    if (replies_.stopped()) break;
    negotiateTask(job, task, summary);
  }
  // One failed negotiation is enough to call the planner (paper section VI.B).
  if (!summary.failed.empty() && config_.planner_fallback && !replies_.stopped()) callPlanner(job.tick, summary);
  port_.negotiationEnded();  // on every path, so the state machine never stays in interact
  return summary;
}

void Negotiator::negotiateTask(const NegotiationJob& job, int task, NegotiationSummary& summary) {
  switch (port_.lockTask(task)) {
    case LockAnswer::Held:
      summary.skipped.push_back(task);  // another agent negotiates this task
      return;
    case LockAnswer::Error:
      summary.failed.push_back(task);   // cannot negotiate it: leave it to the planner
      return;
    case LockAnswer::Granted:
      break;
  }
  const std::size_t expected = port_.expectedReplies();
  const Reply own = port_.ownReply(task);
  const std::uint64_t id = replies_.open(config_.request_tag, expected);
  port_.publishHelpRequest(task, id, job.tick);
  // first_seeded awaits every reply, then keeps what its model says the first check found.
  const bool seeded = config_.reply_policy == ReplyPolicy::FirstSeeded;
  ReplyCollector::Outcome outcome = replies_.wait(
      seeded ? ReplyPolicy::All : config_.reply_policy, config_.reply_timeout_s,
      [&] { port_.publishHelpRequest(task, id, job.tick); }, config_.resend_s);
  if (!outcome.complete && !replies_.stopped()) summary.timed_out.push_back(task);
  std::vector<Reply> candidates = std::move(outcome.replies);
  candidates.push_back(own);  // itself a candidate when capable (chooseWinner drops it otherwise)
  // The model filters the negotiator's own reply too, so what is "seen" does not depend on which
  // survivor won the task's lock (a race through ROS): the same set whoever negotiates.
  if (seeded) {
    candidates = firstSeededReplies(candidates, config_.seed, job.tick, task, config_.seeded_reply_delay_s,
                                    config_.seeded_check_s);
  }
  std::optional<Reply> winner = chooseWinner(candidates);
  if (winner) {
    if (winner->agent == config_.self) {
      port_.awardSelf(task);
      summary.won_by_self.push_back(task);
    } else if (port_.assignTask(winner->agent, task, id, job.tick)) {
      summary.assigned.push_back(task);
    } else {
      winner.reset();  // the winner refused (it broke meanwhile) or could not be reached
    }
  }
  if (!winner) summary.failed.push_back(task);
  port_.publishAllocation(task, id, job.tick, winner);
}

void Negotiator::callPlanner(std::uint32_t tick, NegotiationSummary& summary) {
  switch (port_.lockPlanner()) {
    case LockAnswer::Granted:
      summary.replan_requested = true;
      summary.replan_accepted = port_.requestReplan(tick);
      return;
    case LockAnswer::Held:
      summary.planner_locked_by_other = true;  // a re-plan is already under way
      return;
    case LockAnswer::Error:
      return;
  }
}

}  // namespace glocal_agent
