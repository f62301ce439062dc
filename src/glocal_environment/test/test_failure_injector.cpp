#include <gtest/gtest.h>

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
