// The relink rule: a subscription is made anew only when it lacked links in two checks in a row.
#include <gtest/gtest.h>

#include "glocal_core/relink_rule.h"

namespace {

TEST(RelinkRule, WholeSubscriptionIsNeverRemade) {
  glocal::RelinkRule rule;
  for (int i = 0; i < 5; ++i) EXPECT_FALSE(rule.check(3, 3));
  // More links than the master lists (a publisher gone, its link not yet dropped): not short.
  EXPECT_FALSE(rule.check(4, 3));
  EXPECT_FALSE(rule.check(4, 3));
}

TEST(RelinkRule, ShortInTwoChecksInARowIsRemade) {
  glocal::RelinkRule rule;
  EXPECT_FALSE(rule.check(2, 3));  // may still be negotiating
  EXPECT_TRUE(rule.check(2, 3));   // a check period later: the negotiation failed
}

TEST(RelinkRule, ShortOnceThenWholeIsNotRemade) {
  glocal::RelinkRule rule;
  EXPECT_FALSE(rule.check(2, 3));
  EXPECT_FALSE(rule.check(3, 3));  // the link came: the shortfall is forgotten
  EXPECT_FALSE(rule.check(2, 4));  // a new publisher, first seen short
  EXPECT_TRUE(rule.check(2, 4));
}

TEST(RelinkRule, StartsOverAfterRemaking) {
  glocal::RelinkRule rule;
  EXPECT_FALSE(rule.check(0, 1));
  EXPECT_TRUE(rule.check(0, 1));
  // Remade: the new subscription gets a full check period to negotiate before it counts as short.
  EXPECT_FALSE(rule.check(0, 1));
  EXPECT_TRUE(rule.check(0, 1));
}

// LatchedRule: a subscription linked to its publisher(s) whose latched message does not come.
TEST(LatchedRule, LinkedWithoutTheMessageForThreeChecksIsMadeAnew) {
  glocal::LatchedRule rule;
  EXPECT_FALSE(rule.check(false, 1, 1));
  EXPECT_FALSE(rule.check(false, 1, 1));
  EXPECT_TRUE(rule.check(false, 1, 1));
  // Made anew: three more checks before the next time.
  EXPECT_FALSE(rule.check(false, 1, 1));
  EXPECT_FALSE(rule.check(false, 1, 1));
  EXPECT_TRUE(rule.check(false, 1, 1));
}

TEST(LatchedRule, TheMessageEndsTheWait) {
  glocal::LatchedRule rule;
  EXPECT_FALSE(rule.check(false, 1, 1));
  EXPECT_FALSE(rule.check(false, 1, 1));
  EXPECT_FALSE(rule.check(true, 1, 1));
  EXPECT_FALSE(rule.check(true, 1, 1));
  EXPECT_FALSE(rule.check(true, 1, 1));
}

// Without a link, or short of links, it is RelinkRule's case (negotiate the links), not this one;
// and the count starts over whenever the wait is interrupted.
TEST(LatchedRule, OnlyAWaitOverLinksThatAreAllUpCounts) {
  glocal::LatchedRule rule;
  for (int i = 0; i < 5; ++i) EXPECT_FALSE(rule.check(false, 0, 0));  // no publisher yet
  for (int i = 0; i < 5; ++i) EXPECT_FALSE(rule.check(false, 0, 1));  // its link not up
  EXPECT_FALSE(rule.check(false, 1, 1));
  EXPECT_FALSE(rule.check(false, 1, 1));
  EXPECT_FALSE(rule.check(false, 1, 2));  // a second publisher, not yet linked: start over
  EXPECT_FALSE(rule.check(false, 2, 2));
  EXPECT_FALSE(rule.check(false, 2, 2));
  EXPECT_TRUE(rule.check(false, 2, 2));
}

}  // namespace
