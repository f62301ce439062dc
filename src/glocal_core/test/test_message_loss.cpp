// MessageLoss: the fraction asked for, seeded, and nothing at 0.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "glocal_core/message_loss.h"

TEST(MessageLoss, DropsTheFractionAskedFor) {
  for (double p : {0.01, 0.05, 0.1, 0.5}) {
    glocal::MessageLoss loss(p, 7, 3);
    const int n = 200000;
    int dropped = 0;
    for (int i = 0; i < n; ++i) dropped += loss.drop();
    // Binomial: 5 standard deviations.
    const double sd = std::sqrt(n * p * (1 - p));
    EXPECT_NEAR(dropped, n * p, 5 * sd) << p;
    EXPECT_EQ(loss.dropped(), static_cast<std::uint64_t>(dropped));
  }
}

TEST(MessageLoss, ZeroNeverDrops) {
  glocal::MessageLoss loss(0.0, 1, 1);
  EXPECT_FALSE(loss.enabled());
  for (int i = 0; i < 10000; ++i) ASSERT_FALSE(loss.drop());
}

TEST(MessageLoss, SeededPerRunAndNode) {
  auto draws = [](std::uint64_t seed, std::uint64_t node) {
    glocal::MessageLoss loss(0.3, seed, node);
    std::vector<bool> out;
    for (int i = 0; i < 64; ++i) out.push_back(loss.drop());
    return out;
  };
  EXPECT_EQ(draws(5, 2), draws(5, 2));
  EXPECT_NE(draws(5, 2), draws(5, 3));
  EXPECT_NE(draws(5, 2), draws(6, 2));
}

TEST(MessageLoss, CountsWhatItSawAndDropped) {
  glocal::MessageLoss loss(0.5, 3, 4);
  int dropped = 0;
  for (int i = 0; i < 100; ++i) dropped += loss.drop();
  EXPECT_EQ(loss.seen(), 100u);
  EXPECT_EQ(loss.dropped(), static_cast<std::uint64_t>(dropped));
}
