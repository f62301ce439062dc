#include <gtest/gtest.h>

#include <set>

#include "glocal_environment/failure_injector.h"

using namespace glocal_environment;

TEST(FailureInjector, PaperEquationFiveWindow) {
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    FailureInjector f(3, seed);
    f.schedule(40, 500.0);  // m_D = 500 ticks, t_rp = 40
    ASSERT_TRUE(f.nextTick());
    EXPECT_GE(*f.nextTick(), 40u + 100u);
    EXPECT_LE(*f.nextTick(), 40u + 400u);
  }
}

TEST(FailureInjector, SeededAndCounted) {
  FailureInjector a(2, 7), b(2, 7);
  a.schedule(0, 300);
  b.schedule(0, 300);
  EXPECT_EQ(a.nextTick(), b.nextTick());
  EXPECT_FALSE(a.due(*a.nextTick() - 1));
  EXPECT_TRUE(a.due(*a.nextTick()));
  EXPECT_EQ(a.inject({1, 4, 6}), b.inject({1, 4, 6}));
  EXPECT_FALSE(a.due(100000));  // nothing scheduled after an injection
  a.schedule(10, 300);
  a.inject({2});
  a.schedule(20, 300);
  EXPECT_FALSE(a.nextTick());  // all failures injected
}

TEST(FailureInjector, ZeroFailuresNeverDue) {
  FailureInjector f(0, 1);
  f.schedule(0, 100);
  EXPECT_FALSE(f.due(1000));
}

TEST(FailureInjector, DrawsSpreadOverTheWholeWindow) {
  // eq. 5 is a uniform integer draw on [ceil(0.2 m_D), floor(0.8 m_D)] = [100, 400] for m_D = 500:
  // 400 seeds must reach both ends' neighbourhoods and take many distinct values (a draw pinned
  // to one end, or to the middle, fails).
  std::set<std::uint32_t> seen;
  std::uint32_t lo = ~0u, hi = 0;
  for (std::uint64_t seed = 1; seed <= 400; ++seed) {
    FailureInjector f(1, seed);
    f.schedule(0, 500.0);
    const std::uint32_t t = *f.nextTick();
    seen.insert(t);
    lo = std::min(lo, t);
    hi = std::max(hi, t);
  }
  EXPECT_LE(lo, 110u);
  EXPECT_GE(hi, 390u);
  EXPECT_GE(seen.size(), 200u);
}

TEST(FailureInjector, WindowBoundsRoundInward) {
  // m_D = 7: [ceil(1.4), floor(5.6)] = [2, 5]; every value reachable, none outside.
  std::set<std::uint32_t> seen;
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    FailureInjector f(1, seed);
    f.schedule(10, 7.0);
    seen.insert(*f.nextTick());
  }
  EXPECT_EQ(seen, (std::set<std::uint32_t>{12, 13, 14, 15}));
}

TEST(FailureInjector, VictimIsAnyCandidate) {
  std::set<int> victims;
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    FailureInjector f(1, seed);
    victims.insert(f.inject({2, 5, 7}));
  }
  EXPECT_EQ(victims, (std::set<int>{2, 5, 7}));
}
