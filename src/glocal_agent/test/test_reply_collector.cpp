// ReplyCollector: which replies a negotiator decides on, under each policy, across threads.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "glocal_agent/reply_collector.h"

using namespace glocal_agent;
using namespace std::chrono_literals;

TEST(ReplyCollector, AllWaitsForEveryExpectedReply) {
  ReplyCollector c;
  const auto id = c.open(1, 3);
  std::thread helpers([&] {
    for (const char* name : {"b", "c", "d"}) {
      std::this_thread::sleep_for(20ms);
      c.add(id, Reply{name, 0.0, 1.0});
    }
  });
  const auto out = c.wait(ReplyPolicy::All, 30.0);
  helpers.join();
  EXPECT_TRUE(out.complete);
  EXPECT_EQ(out.replies.size(), 3u);
}

TEST(ReplyCollector, FirstStopsAtTheFirstCheckThatFindsAReply) {
  // One reply is there when the wait starts; two more come 300 ms later. The paper's rule decides
  // on the one it found; waiting for all would see three.
  ReplyCollector c;
  const auto id = c.open(1, 3);
  c.add(id, Reply{"b", 0.0, 1.0});
  std::thread late([&] {
    std::this_thread::sleep_for(300ms);
    c.add(id, Reply{"c", 0.0, 1.0});
    c.add(id, Reply{"d", 0.0, 1.0});
  });
  const auto out = c.wait(ReplyPolicy::First, 30.0);
  late.join();
  EXPECT_TRUE(out.complete);
  ASSERT_EQ(out.replies.size(), 1u);
  EXPECT_EQ(out.replies[0].agent, "b");
}

TEST(ReplyCollector, FirstWithNobodyToAskDoesNotWait) {
  ReplyCollector c;
  c.open(1, 0);
  const auto out = c.wait(ReplyPolicy::First, 5.0);
  EXPECT_TRUE(out.complete);  // not a t_w expiry
  EXPECT_TRUE(out.replies.empty());
}

TEST(ReplyCollector, AllWithNobodyToAskDoesNotWait) {
  ReplyCollector c;
  c.open(1, 0);
  EXPECT_TRUE(c.wait(ReplyPolicy::All, 5.0).complete);
}

TEST(ReplyCollector, TimeoutReturnsWhatArrivedAndSaysSo) {
  ReplyCollector c;
  const auto id = c.open(1, 2);
  c.add(id, Reply{"b", 0.0, 1.0});
  const auto out = c.wait(ReplyPolicy::All, 0.05);
  EXPECT_FALSE(out.complete);
  EXPECT_EQ(out.replies.size(), 1u);
}

TEST(ReplyCollector, LateRepliesToAClosedRequestAreDropped) {
  ReplyCollector c;
  const auto first = c.open(1, 1);
  c.add(first, Reply{"b", 0.0, 1.0});
  c.wait(ReplyPolicy::All, 1.0);
  EXPECT_FALSE(c.add(first, Reply{"c", 0.0, 1.0}));  // closed
  const auto second = c.open(1, 1);
  EXPECT_NE(first, second);
  EXPECT_FALSE(c.add(first, Reply{"c", 0.0, 1.0}));  // an older request's reply
  EXPECT_TRUE(c.add(second, Reply{"d", 0.0, 1.0}));
  const auto out = c.wait(ReplyPolicy::All, 1.0);
  ASSERT_EQ(out.replies.size(), 1u);
  EXPECT_EQ(out.replies[0].agent, "d");
}

TEST(ReplyCollector, RequestIdsCarryTheAgentTag) {
  ReplyCollector a, b;
  EXPECT_NE(a.open(1, 0), b.open(2, 0));
  EXPECT_EQ(b.open(2, 0) >> 32, 2u);
}

TEST(ReplyCollector, StopWakesAWaitingNegotiator) {
  ReplyCollector c;
  c.open(1, 5);
  std::thread stopper([&] {
    std::this_thread::sleep_for(50ms);
    c.stop();
  });
  const auto out = c.wait(ReplyPolicy::All, 30.0);
  stopper.join();
  EXPECT_FALSE(out.complete);
  EXPECT_TRUE(c.stopped());
}

TEST(ReplyCollector, ASecondReplyOfTheSameResponderReplacesItsFirst) {
  // A re-sent request is answered again: it must not count as a second helper.
  ReplyCollector c;
  const auto id = c.open(1, 2);
  c.add(id, Reply{"b", 0.0, 1.0});
  c.add(id, Reply{"b", 0.0, 2.0});
  const auto out = c.wait(ReplyPolicy::All, 0.2);
  EXPECT_FALSE(out.complete);  // still one of two helpers
  ASSERT_EQ(out.replies.size(), 1u);
  EXPECT_EQ(out.replies[0].utility, 2.0);
}

TEST(ReplyCollector, LostRequestIsSentAgainUntilTheRepliesAreIn) {
  // The first send (the original request) and the first re-send are "lost"; the second re-send
  // is answered (from another thread, as replies come).
  ReplyCollector c;
  const auto id = c.open(1, 1);
  int sends = 0;
  std::thread helper;
  const auto out = c.wait(ReplyPolicy::All, 30.0, [&] {
    if (++sends == 2) helper = std::thread([&c, id] { c.add(id, Reply{"b", 0.0, 1.0}); });
  }, 0.02);
  helper.join();  // before c goes (TSan found the detached version racing with ~ReplyCollector)
  EXPECT_TRUE(out.complete);
  EXPECT_EQ(out.resends, 2);
  EXPECT_EQ(sends, 2);
}

TEST(ReplyCollector, NoResendWhenEveryReplyIsAlreadyThere) {
  ReplyCollector c;
  const auto id = c.open(1, 1);
  c.add(id, Reply{"b", 0.0, 1.0});
  int sends = 0;
  const auto out = c.wait(ReplyPolicy::All, 30.0, [&] { ++sends; }, 0.01);
  EXPECT_TRUE(out.complete);
  EXPECT_EQ(sends, 0);
}
