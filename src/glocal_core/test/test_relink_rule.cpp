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

}  // namespace
