// SharedSchedule: the firing times of members off a shared tick, worked out by hand.
#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "glocal_core/shared_schedule.h"

namespace {

using Ids = std::vector<glocal::SharedSchedule::Id>;

TEST(SharedSchedule, AMemberFiresOnePeriodAfterItStartedThenEveryPeriod) {
  glocal::SharedSchedule s;
  s.add(7, 0.5, 0.2, true);  // due 0.7, 1.2, 1.7, ...
  EXPECT_EQ(s.due(0.5), Ids{});
  EXPECT_EQ(s.due(0.7), Ids{7});
  EXPECT_EQ(s.due(1.0), Ids{});
  EXPECT_EQ(s.due(1.2), Ids{7});
  EXPECT_EQ(s.due(1.7), Ids{7});
}

TEST(SharedSchedule, TicksEveryPeriodFireAStartedMemberOncePerTick) {
  glocal::SharedSchedule s;
  s.add(1, 1.0, 0.3, true);  // due 1.3: ticks at 1, 2, 3, 4 fire it at 2, 3, 4
  EXPECT_EQ(s.due(1.0), Ids{});
  EXPECT_EQ(s.due(2.0), Ids{1});
  EXPECT_EQ(s.due(3.0), Ids{1});
  EXPECT_EQ(s.due(4.0), Ids{1});
}

TEST(SharedSchedule, ALateTickFiresOnceAndMakesUpNoMissedFiring) {
  glocal::SharedSchedule s;
  s.add(1, 1.0, 0.0, true);  // due 1.0; the tick comes at 3.5: once, then due 4.0 (own phase)
  EXPECT_EQ(s.due(3.5), Ids{1});
  EXPECT_EQ(s.due(3.8), Ids{});
  EXPECT_EQ(s.due(4.0), Ids{1});
}

TEST(SharedSchedule, ATickATenthOfAPeriodEarlyFiresAMemberAndItsNextDueIsAWholePeriodOn) {
  glocal::SharedSchedule s;
  s.add(1, 1.0, 0.0, true);  // due 1.0: a tick at 0.95 takes it (within 0.1), not one at 0.85
  EXPECT_EQ(s.due(0.85), Ids{});
  EXPECT_EQ(s.due(0.95), Ids{1});
  EXPECT_EQ(s.due(1.0), Ids{});  // next due 2.0, not 1.0 again
  EXPECT_EQ(s.due(1.85), Ids{});
  EXPECT_EQ(s.due(1.95), Ids{1});
}

TEST(SharedSchedule, AStoppedMemberDoesNotFireAndRestartsAPeriodAfterItsStart) {
  glocal::SharedSchedule s;
  s.add(1, 1.0, 0.0, false);
  EXPECT_FALSE(s.started(1));
  EXPECT_FALSE(s.anyStarted());
  EXPECT_EQ(s.due(5.0), Ids{});
  s.start(1, 5.0);  // due 6.0
  s.start(1, 5.5);  // already started: still due 6.0
  EXPECT_TRUE(s.started(1));
  EXPECT_TRUE(s.anyStarted());
  EXPECT_EQ(s.due(5.8), Ids{});
  EXPECT_EQ(s.due(6.0), Ids{1});
  s.stop(1);
  EXPECT_EQ(s.due(7.0), Ids{});
  s.start(1, 7.2);  // due 8.2, not 8.0
  EXPECT_EQ(s.due(8.0), Ids{});
  EXPECT_EQ(s.due(8.2), Ids{1});
}

TEST(SharedSchedule, MembersOfOnePeriodFireInIdOrderAndARemovedOneNoMore) {
  glocal::SharedSchedule s;
  s.add(9, 0.5, 0.0, true);
  s.add(2, 0.5, 0.1, true);
  s.add(5, 0.5, 0.0, false);
  EXPECT_EQ(s.due(0.6), (Ids{2, 9}));
  s.remove(9);
  s.remove(42);  // unknown: nothing
  EXPECT_EQ(s.due(1.1), Ids{2});
  EXPECT_FALSE(s.started(9));
}

TEST(SharedSchedule, APeriodThatIsNotPositiveIsRefused) {
  glocal::SharedSchedule s;
  EXPECT_THROW(s.add(1, 0.0, 0.0, true), std::invalid_argument);
  EXPECT_THROW(s.add(1, -1.0, 0.0, true), std::invalid_argument);
  EXPECT_FALSE(s.started(1));
}

}  // namespace
