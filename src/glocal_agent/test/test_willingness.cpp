#include <gtest/gtest.h>

#include "glocal_agent/willingness.h"

using namespace glocal_agent;

TEST(Willingness, NegativeWithoutCapability) {
  EXPECT_EQ(willingness(0b01, 0), 0.0);
  EXPECT_EQ(willingness(0b01, 1), -1.0);
}

TEST(Willingness, UtilityIsOneOverMinimumDistance) {
  // eq. 2: no allocation -> distance from the agent.
  EXPECT_DOUBLE_EQ(utility({0, 0}, {}, {3, 4}), 1.0 / 5.0);
  // eq. 3: the closest of the agent and its allocated tasks.
  EXPECT_DOUBLE_EQ(utility({0, 0}, {{10, 10}, {3, 5}}, {3, 4}), 1.0);
  // Standing on the task: finite.
  EXPECT_DOUBLE_EQ(utility({3, 4}, {}, {3, 4}), 1.0 / kMinUtilityDistance_m);
}

TEST(Negotiation, HighestValueWinsNegativeIgnored) {
  const std::vector<Reply> replies = {{"b", 0.0, 0.2}, {"a", -1.0, 5.0}, {"c", 0.0, 0.5}};
  const auto w = chooseWinner(replies);
  ASSERT_TRUE(w);
  EXPECT_EQ(w->agent, "c");
  EXPECT_DOUBLE_EQ(w->value(), 0.5);
}

TEST(Negotiation, TiesGoToTheSmallerNameWhateverTheOrder) {
  EXPECT_EQ(chooseWinner({{"b", 0, 1}, {"a", 0, 1}})->agent, "a");
  EXPECT_EQ(chooseWinner({{"a", 0, 1}, {"b", 0, 1}})->agent, "a");
}

TEST(Negotiation, FailsWhenNobodyCapableReplied) {
  EXPECT_FALSE(chooseWinner({{"a", -1, 3}, {"b", -1, 9}}));
  EXPECT_FALSE(chooseWinner({}));
}

TEST(Negotiation, ReplyPolicies) {
  EXPECT_FALSE(enoughReplies(ReplyPolicy::First, 0, 3));
  EXPECT_TRUE(enoughReplies(ReplyPolicy::First, 1, 3));
  EXPECT_FALSE(enoughReplies(ReplyPolicy::All, 2, 3));
  EXPECT_TRUE(enoughReplies(ReplyPolicy::All, 3, 3));
  EXPECT_TRUE(enoughReplies(ReplyPolicy::All, 0, 0));
}

TEST(Willingness, DispositionShiftsCapableAgentsOnly) {
  EXPECT_EQ(willingness(0b01, 0, -0.5), -0.5);
  EXPECT_EQ(willingness(0b01, 0, 0.3), 0.3);
  EXPECT_EQ(willingness(0b01, 1, 0.9), -1.0);   // still unable
  EXPECT_EQ(willingness(0b01, 0, -7.0), -1.0);  // clamped to [-1, 1]
}
