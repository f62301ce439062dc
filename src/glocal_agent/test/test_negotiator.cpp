// The help-request protocol (Negotiator) against an in-memory port: every path of paper sections
// IV.C and VI.B. Oracles are the protocol's rules applied by hand to the scripted replies.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "glocal_agent/negotiator.h"
#include "glocal_agent/seeded_replies.h"

using namespace glocal_agent;

namespace {

// Records every call; answers from a script. Help requests are answered synchronously with the
// replies scripted for the task (those arrive before the negotiator starts waiting).
class FakePort : public NegotiationPort {
 public:
  std::map<int, LockAnswer> task_lock;          // default Granted
  LockAnswer planner_lock = LockAnswer::Granted;
  std::size_t expected = 2;
  std::map<int, Reply> own;                      // default: incapable
  std::map<int, std::vector<Reply>> replies;     // scripted replies per task
  std::map<std::string, bool> accepts;           // default true
  Negotiator* negotiator = nullptr;

  std::vector<int> locked, requested, self_awards;
  std::vector<std::pair<std::string, int>> assignments;
  std::vector<std::pair<int, std::string>> allocations;  // task, winner ("" = failed)
  std::vector<std::uint32_t> replans;
  int planner_lock_calls = 0;
  int started = 0, ended = 0;
  RepairDecision decision = RepairDecision::Local;

  LockAnswer lockTask(int task) override {
    locked.push_back(task);
    return task_lock.count(task) ? task_lock[task] : LockAnswer::Granted;
  }
  LockAnswer lockPlanner() override {
    ++planner_lock_calls;
    return planner_lock;
  }
  std::size_t expectedReplies() override { return expected; }
  Reply ownReply(int task) override { return own.count(task) ? own[task] : Reply{"me", -1.0, 1.0}; }
  void publishHelpRequest(int task, std::uint64_t id, std::uint32_t) override {
    requested.push_back(task);
    for (const Reply& r : replies[task]) negotiator->replies().add(id, r);
  }
  bool assignTask(const std::string& winner, int task, std::uint64_t, std::uint32_t) override {
    assignments.emplace_back(winner, task);
    return accepts.count(winner) ? accepts[winner] : true;
  }
  void awardSelf(int task) override { self_awards.push_back(task); }
  void publishAllocation(int task, std::uint64_t, std::uint32_t, const std::optional<Reply>& w) override {
    allocations.emplace_back(task, w ? w->agent : "");
  }
  bool requestReplan(std::uint32_t tick) override {
    replans.push_back(tick);
    return true;
  }
  void negotiationStarted() override { ++started; }
  void negotiationEnded() override { ++ended; }
  RepairDecision decideRepair(const NegotiationJob&) override { return decision; }
};

NegotiatorConfig config(ReplyPolicy policy = ReplyPolicy::All, double timeout_s = 5.0, bool glocal = true) {
  NegotiatorConfig c;
  c.glocal = glocal;
  c.reply_policy = policy;
  c.reply_timeout_s = timeout_s;
  c.self = "me";
  c.request_tag = 1;
  return c;
}

struct Fixture {
  explicit Fixture(NegotiatorConfig c) : negotiator(c, port) { port.negotiator = &negotiator; }
  FakePort port;
  Negotiator negotiator;
};

NegotiationJob job(std::vector<int> pending, std::uint32_t tick = 40) { return NegotiationJob{tick, 3, std::move(pending)}; }

}  // namespace

TEST(Negotiator, SuccessAwardsTheHighestValueAndNeverCallsThePlanner) {
  Fixture f(config());
  f.port.replies[7] = {{"b", 0.0, 0.1}, {"c", 0.0, 0.4}};  // values 0.1 and 0.4
  const auto s = f.negotiator.run(job({7}));
  EXPECT_EQ(f.port.locked, std::vector<int>{7});
  EXPECT_EQ(f.port.requested, std::vector<int>{7});
  ASSERT_EQ(f.port.assignments.size(), 1u);
  EXPECT_EQ(f.port.assignments[0], std::make_pair(std::string("c"), 7));
  EXPECT_EQ(f.port.allocations, (std::vector<std::pair<int, std::string>>{{7, "c"}}));
  EXPECT_EQ(s.assigned, std::vector<int>{7});
  EXPECT_TRUE(s.failed.empty());
  EXPECT_TRUE(s.timed_out.empty());  // both expected replies came
  EXPECT_EQ(f.port.planner_lock_calls, 0);
  EXPECT_TRUE(f.port.replans.empty());
  EXPECT_EQ(f.port.started, 1);
  EXPECT_EQ(f.port.ended, 1);
}

TEST(Negotiator, WillingnessOutweighsUtility) {
  // eq. 4: value = w + u. b is closer (u 0.5) but indifferent (w 0); c is eager (w 0.3, u 0.25).
  Fixture f(config());
  f.port.replies[1] = {{"b", 0.0, 0.5}, {"c", 0.3, 0.25}};
  f.negotiator.run(job({1}));
  ASSERT_EQ(f.port.assignments.size(), 1u);
  EXPECT_EQ(f.port.assignments[0].first, "c");  // 0.55 > 0.5
}

TEST(Negotiator, TieGoesToTheSmallerNameWhateverTheArrivalOrder) {
  Fixture f(config());
  f.port.replies[1] = {{"d", 0.0, 0.5}, {"b", 0.0, 0.5}};
  f.negotiator.run(job({1}));
  ASSERT_EQ(f.port.assignments.size(), 1u);
  EXPECT_EQ(f.port.assignments[0].first, "b");
}

TEST(Negotiator, NobodyWillingFailsAndCallsThePlannerOnce) {
  Fixture f(config());
  f.port.replies[4] = {{"b", -1.0, 9.0}, {"c", -0.2, 3.0}};  // negative willingness is dropped
  f.port.replies[5] = {{"b", -1.0, 1.0}, {"c", -1.0, 1.0}};
  const auto s = f.negotiator.run(job({4, 5}, 12));
  EXPECT_TRUE(f.port.assignments.empty());
  EXPECT_EQ(f.port.allocations, (std::vector<std::pair<int, std::string>>{{4, ""}, {5, ""}}));
  EXPECT_EQ(s.failed, (std::vector<int>{4, 5}));
  EXPECT_EQ(f.port.planner_lock_calls, 1);
  EXPECT_EQ(f.port.replans, std::vector<std::uint32_t>{12});  // the failure's tick
  EXPECT_TRUE(s.replan_requested);
  EXPECT_EQ(f.port.ended, 1);
}

TEST(Negotiator, OneFailedTaskOfSeveralStillCallsThePlannerAfterAllAreNegotiated) {
  Fixture f(config());
  f.port.replies[1] = {{"b", 0.0, 0.3}};
  f.port.replies[2] = {{"b", -1.0, 0.3}};
  f.port.replies[3] = {{"c", 0.0, 0.3}};
  f.port.expected = 1;
  const auto s = f.negotiator.run(job({1, 2, 3}));
  EXPECT_EQ(f.port.requested, (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(s.failed, std::vector<int>{2});
  EXPECT_EQ(f.port.replans.size(), 1u);
}

TEST(Negotiator, LockHeldByAnotherAgentSkipsTheTaskWithoutARequest) {
  Fixture f(config());
  f.port.task_lock[6] = LockAnswer::Held;
  const auto s = f.negotiator.run(job({6}));
  EXPECT_EQ(f.port.locked, std::vector<int>{6});
  EXPECT_TRUE(f.port.requested.empty());
  EXPECT_TRUE(f.port.allocations.empty());
  EXPECT_EQ(s.skipped, std::vector<int>{6});
  EXPECT_EQ(f.port.planner_lock_calls, 0);
  EXPECT_EQ(f.port.ended, 1);
}

TEST(Negotiator, UnreachableLockServiceLeavesTheTaskToThePlanner) {
  Fixture f(config());
  f.port.task_lock[6] = LockAnswer::Error;
  const auto s = f.negotiator.run(job({6}));
  EXPECT_TRUE(f.port.requested.empty());
  EXPECT_EQ(s.failed, std::vector<int>{6});
  EXPECT_EQ(f.port.replans.size(), 1u);
}

TEST(Negotiator, OwnReplyCompetesAndWinsWithoutAnAssignCall) {
  Fixture f(config());
  f.port.own[2] = Reply{"me", 0.0, 0.9};
  f.port.replies[2] = {{"b", 0.0, 0.5}};
  f.port.expected = 1;
  const auto s = f.negotiator.run(job({2}));
  EXPECT_TRUE(f.port.assignments.empty());
  EXPECT_EQ(f.port.self_awards, std::vector<int>{2});
  EXPECT_EQ(f.port.allocations, (std::vector<std::pair<int, std::string>>{{2, "me"}}));
  EXPECT_EQ(s.won_by_self, std::vector<int>{2});
}

TEST(Negotiator, IncapableNegotiatorIsNoCandidate) {
  Fixture f(config());
  f.port.own[2] = Reply{"me", -1.0, 1000.0};  // standing on the task, but without its capability
  f.port.replies[2] = {{"b", 0.0, 0.01}};
  f.port.expected = 1;
  f.negotiator.run(job({2}));
  EXPECT_TRUE(f.port.self_awards.empty());
  ASSERT_EQ(f.port.assignments.size(), 1u);
  EXPECT_EQ(f.port.assignments[0].first, "b");
}

TEST(Negotiator, WinnerThatRefusesTheAssignmentFailsTheNegotiation) {
  // A helper that replied and then broke (or vanished) refuses assign_task: the task is not
  // silently lost, the negotiation counts as failed and the planner is called.
  Fixture f(config());
  f.port.replies[8] = {{"b", 0.0, 0.9}, {"c", 0.0, 0.2}};
  f.port.accepts["b"] = false;
  const auto s = f.negotiator.run(job({8}));
  EXPECT_EQ(f.port.assignments.size(), 1u);
  EXPECT_EQ(f.port.allocations, (std::vector<std::pair<int, std::string>>{{8, ""}}));
  EXPECT_EQ(s.failed, std::vector<int>{8});
  EXPECT_EQ(f.port.replans.size(), 1u);
}

TEST(Negotiator, ReplyTimeoutDecidesOnTheRepliesReceived) {
  // Three replies expected, one arrives: after t_w the negotiator decides with what it has.
  Fixture f(config(ReplyPolicy::All, 0.05));
  f.port.expected = 3;
  f.port.replies[1] = {{"c", 0.0, 0.2}};
  const auto s = f.negotiator.run(job({1}));
  EXPECT_EQ(s.assigned, std::vector<int>{1});
  EXPECT_EQ(s.timed_out, std::vector<int>{1});
  ASSERT_EQ(f.port.assignments.size(), 1u);
  EXPECT_EQ(f.port.assignments[0].first, "c");
}

TEST(Negotiator, PlannerApproachOnlyLocksThePlannerAndRequestsTheReplan) {
  Fixture f(config(ReplyPolicy::All, 5.0, /*glocal=*/false));
  const auto s = f.negotiator.run(job({1, 2}, 77));
  EXPECT_TRUE(f.port.locked.empty());
  EXPECT_TRUE(f.port.requested.empty());
  EXPECT_EQ(f.port.replans, std::vector<std::uint32_t>{77});
  EXPECT_EQ(f.port.started, 0);  // no negotiation, no interact state
  EXPECT_TRUE(s.replan_requested);
}

TEST(Negotiator, PlannerLockHeldElsewhereMeansNoSecondRequest) {
  Fixture f(config(ReplyPolicy::All, 5.0, /*glocal=*/false));
  f.port.planner_lock = LockAnswer::Held;
  const auto s = f.negotiator.run(job({1}));
  EXPECT_EQ(f.port.planner_lock_calls, 1);
  EXPECT_TRUE(f.port.replans.empty());
  EXPECT_TRUE(s.planner_locked_by_other);
}

TEST(Negotiator, NothingPendingDoesNothing) {
  Fixture f(config());
  f.negotiator.run(job({}));
  Fixture g(config(ReplyPolicy::All, 5.0, false));
  g.negotiator.run(job({}));
  EXPECT_TRUE(f.port.locked.empty());
  EXPECT_EQ(f.port.started, 0);
  EXPECT_EQ(g.port.planner_lock_calls, 0);
}

TEST(Negotiator, StoppedNegotiatorStillLeavesTheInteractState) {
  Fixture f(config());
  f.negotiator.replies().stop();
  f.negotiator.run(job({1, 2}));
  EXPECT_EQ(f.port.started, 1);
  EXPECT_EQ(f.port.ended, 1);
  EXPECT_TRUE(f.port.replans.empty());
}

TEST(Negotiator, AStrategyThatSaysPlannerSkipsTheNegotiationAndCallsThePlannerAtOnce) {
  Fixture f(config());
  f.port.decision = RepairDecision::Planner;
  f.port.replies[4] = {{"b", 0.0, 0.5}};  // somebody would have taken it
  const auto s = f.negotiator.run(job({4, 5}, 21));
  EXPECT_TRUE(f.port.locked.empty());
  EXPECT_TRUE(f.port.requested.empty());
  EXPECT_EQ(f.port.replans, std::vector<std::uint32_t>{21});
  EXPECT_TRUE(s.planner_by_strategy);
  EXPECT_TRUE(s.replan_requested);
  EXPECT_EQ(f.port.started, 0) << "no negotiation: the agent never enters its interact state";
}

TEST(Negotiator, WithoutPlannerFallbackAFailedNegotiationLeavesTheTaskUnplaced) {
  NegotiatorConfig c = config();
  c.planner_fallback = false;  // approach agents
  Fixture f(c);
  f.port.replies[4] = {{"b", -1.0, 9.0}, {"c", -1.0, 3.0}};
  const auto s = f.negotiator.run(job({4}));
  EXPECT_EQ(s.failed, std::vector<int>{4});
  EXPECT_EQ(f.port.planner_lock_calls, 0);
  EXPECT_TRUE(f.port.replans.empty());
  EXPECT_EQ(f.port.allocations, (std::vector<std::pair<int, std::string>>{{4, ""}}));
}

TEST(Negotiator, FirstSeededDecidesOnTheRepliesItsModelLetsThroughTheFirstCheck) {
  // b is willing; c and the negotiator itself ("me", the fake's own reply) are not. With a check
  // period far below any gap between two delays only the earliest reply is seen — the
  // negotiator's own included: b wins when its modelled delay is the smallest, else the task
  // fails and the planner is called. Seeds 1..40 give both.
  int b_first_runs = 0, c_first_runs = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    NegotiatorConfig c = config(ReplyPolicy::FirstSeeded);
    c.seed = seed;
    c.seeded_reply_delay_s = 0.01;
    c.seeded_check_s = 1e-12;
    Fixture f(c);
    f.port.replies[6] = {{"b", 0.0, 0.5}, {"c", -1.0, 0.9}};
    const auto s = f.negotiator.run(job({6}));
    EXPECT_TRUE(s.timed_out.empty()) << "every reply was awaited, as with `all`";
    const double b = seededReplyDelay_s(seed, 40, 6, "b", 0.01);
    if (b < seededReplyDelay_s(seed, 40, 6, "c", 0.01) && b < seededReplyDelay_s(seed, 40, 6, "me", 0.01)) {
      ++b_first_runs;
      EXPECT_EQ(s.assigned, std::vector<int>{6}) << "seed " << seed;
    } else {
      ++c_first_runs;
      EXPECT_EQ(s.failed, std::vector<int>{6}) << "seed " << seed;
      EXPECT_EQ(f.port.replans.size(), 1u);
    }
    // A check period longer than every delay sees both: b wins.
    c.seeded_check_s = 1.0;
    Fixture g(c);
    g.port.replies[6] = f.port.replies[6];
    EXPECT_EQ(g.negotiator.run(job({6})).assigned, std::vector<int>{6});
  }
  EXPECT_GT(b_first_runs, 5);
  EXPECT_GT(c_first_runs, 5);
}

namespace glocal_agent {
namespace {

// NegotiatorConfig::of, the one place a run's parameters become negotiation settings.
TEST(NegotiatorConfigOf, EveryFieldComesFromTheRunAndTheAgent) {
  glocal::RunConfig run;
  run.approach = glocal::Approach::Glocal;
  run.reply_policy = ReplyPolicy::FirstSeeded;
  run.seeded_reply_delay_s = 0.25;
  run.seeded_check_s = 0.125;
  run.reply_timeout_s = 7.5;
  run.message_loss = 0.0;
  run.resend_s = 0.05;
  run.help_resend_s = 2.5;
  NegotiatorConfig c = NegotiatorConfig::of(run, "agent_3", 3, 42);
  EXPECT_TRUE(c.glocal);
  EXPECT_TRUE(c.planner_fallback);
  EXPECT_EQ(c.reply_policy, ReplyPolicy::FirstSeeded);
  EXPECT_EQ(c.seed, 42u);
  EXPECT_EQ(c.seeded_reply_delay_s, 0.25);
  EXPECT_EQ(c.seeded_check_s, 0.125);
  EXPECT_EQ(c.reply_timeout_s, 7.5);
  EXPECT_EQ(c.resend_s, 2.5);  // no loss: now and then (a respawned relay lost the request)
  EXPECT_EQ(c.self, "agent_3");
  EXPECT_EQ(c.request_tag, 4u);  // index + 1: agent 0's ids are apart from a tag of 0
  run.message_loss = 0.05;
  c = NegotiatorConfig::of(run, "agent_3", 3, 42);
  EXPECT_EQ(c.resend_s, 0.05);  // under loss: often
}

TEST(NegotiatorConfigOf, TheApproachDecidesNegotiationAndFallback) {
  glocal::RunConfig run;
  run.approach = glocal::Approach::Planner;
  EXPECT_FALSE(NegotiatorConfig::of(run, "a", 0, 1).glocal);
  EXPECT_TRUE(NegotiatorConfig::of(run, "a", 0, 1).planner_fallback);
  run.approach = glocal::Approach::Agents;
  EXPECT_TRUE(NegotiatorConfig::of(run, "a", 0, 1).glocal);
  EXPECT_FALSE(NegotiatorConfig::of(run, "a", 0, 1).planner_fallback);
  run.approach = glocal::Approach::Adaptive;
  EXPECT_TRUE(NegotiatorConfig::of(run, "a", 0, 1).glocal);
  EXPECT_TRUE(NegotiatorConfig::of(run, "a", 0, 1).planner_fallback);
}

TEST(NegotiatorConfigOf, UnderMessageLossHelpRequestsGoAgainEveryResendPeriod) {
  glocal::RunConfig run;
  run.message_loss = 0.1;
  run.resend_s = 0.05;
  EXPECT_EQ(NegotiatorConfig::of(run, "a", 0, 1).resend_s, 0.05);
}

}  // namespace
}  // namespace glocal_agent
