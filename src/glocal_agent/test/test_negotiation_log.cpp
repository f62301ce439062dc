// What an agent logs of a negotiation and of a re-plan follow-up (negotiation_log.h): the level
// and the words of each line, written out by hand.
#include <gtest/gtest.h>

#include "glocal_agent/negotiation_log.h"

using namespace glocal_agent;

namespace {
glocal::Mission twoAgents() {
  glocal::Mission m;
  m.name = "m";
  m.capabilities = {"c"};
  m.agents = {{"a0", {0, 0}, 0b1}, {"a1", {10, 0}, 0b1}};
  return m;
}
}  // namespace

TEST(NegotiationLog, AQuietRoundSaysNothing) {
  const glocal::Mission m = twoAgents();
  NegotiationJob job;
  job.failed_agent = 0;
  EXPECT_TRUE(negotiationLines(m, "a1", job, NegotiationSummary(), glocal::RunConfig()).empty());
}

TEST(NegotiationLog, TimeoutsFailuresAndTheStrategyAreEachOneLine) {
  const glocal::Mission m = twoAgents();
  glocal::RunConfig run;
  run.reply_timeout_s = 2.5;
  run.replan_strategy = glocal::ReplanStrategy::Makespan;
  NegotiationJob job;
  job.failed_agent = 0;
  NegotiationSummary summary;
  summary.timed_out = {3, 4};
  summary.failed = {4};
  summary.replan_requested = true;
  summary.planner_by_strategy = true;
  const std::vector<LogLine> lines = negotiationLines(m, "a1", job, summary, run);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0].level, LogLevel::Warn);
  EXPECT_EQ(lines[0].text, "a1: t_w = 2.5 s passed before every reply came, for 2 task(s) of a0");
  EXPECT_EQ(lines[1].level, LogLevel::Info);
  EXPECT_EQ(lines[1].text, "a1: 1 of the tasks of a0 found no helper; re-plan requested");
  EXPECT_EQ(lines[2].text, std::string("a1: a0 sent to the planner by replan_strategy ") +
                               glocal::name(glocal::ReplanStrategy::Makespan));
  job.failed_agent = -1;  // an allocation round: nobody failed
  summary = NegotiationSummary();
  summary.failed = {1, 2};
  EXPECT_EQ(negotiationLines(m, "a0", job, summary, run)[0].text,
            "a0: 2 of the tasks of the allocation round found no helper");
}

TEST(NegotiationLog, AFollowUpIsReportedWhenItTookMoreRequestsOrFailed) {
  glocal::ReplanFollowUp follow;
  follow.served = true;
  EXPECT_TRUE(followUpLines("a0", 9, follow, false).empty());  // served at once
  follow.requests = 2;
  const auto served = followUpLines("a0", 9, follow, false);
  ASSERT_EQ(served.size(), 1u);
  EXPECT_EQ(served[0].level, LogLevel::Warn);
  EXPECT_EQ(served[0].text, "a0: re-plan of tick 9 served after 2 more request(s)");
  follow.served = false;
  const auto failed = followUpLines("a0", 9, follow, false);
  ASSERT_EQ(failed.size(), 1u);
  EXPECT_EQ(failed[0].level, LogLevel::Error);
  EXPECT_EQ(failed[0].text, "a0: re-plan of tick 9 not served after 2 more request(s); releasing the planner lock");
  EXPECT_TRUE(followUpLines("a0", 9, follow, true).empty());  // shutting down: no error
}
