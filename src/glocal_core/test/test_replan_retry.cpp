// followReplan: retries bounded, pauses doubling, no retry once the plan is in.
#include <gtest/gtest.h>

#include <vector>

#include "glocal_core/replan_retry.h"

namespace {

// A planner that answers from a script: request k (0-based, counting only those sent through
// this port) is accepted when accept[k]; a wait returns plan_after_request == k.
class ScriptedPlanner : public glocal::ReplanPort {
 public:
  std::vector<bool> accept;
  int serve_on_wait = -1;  // the wait after this many requests gets the plan (-1: never)
  int requests = 0;
  int waits = 0;
  std::vector<double> pauses;
  bool shutting_down_after_pause = false;

  bool requestReplan(std::uint32_t) override {
    const bool ok = requests < static_cast<int>(accept.size()) && accept[requests];
    ++requests;
    return ok;
  }
  bool awaitPlan(std::uint32_t, double) override {
    ++waits;
    return serve_on_wait >= 0 && requests == serve_on_wait;
  }
  bool pause(double s) override {
    pauses.push_back(s);
    return !shutting_down_after_pause;
  }
};

glocal::ReplanRetryPolicy policy(int retries) {
  glocal::ReplanRetryPolicy p;
  p.retries = retries;
  p.first_pause_s = 0.5;
  p.timeout_s = 10.0;
  return p;
}

TEST(ReplanRetry, PlanOfTheFirstRequestNeedsNoRetry) {
  ScriptedPlanner planner;
  planner.serve_on_wait = 0;
  const auto out = glocal::followReplan(planner, 7, /*requested=*/true, policy(3));
  EXPECT_TRUE(out.served);
  EXPECT_EQ(out.requests, 0);
  EXPECT_TRUE(planner.pauses.empty());
}

TEST(ReplanRetry, FailedFirstRequestIsRetriedWithoutWaiting) {
  // The planner was down when the lock holder asked (requested = false): no wait for a plan that
  // cannot come, a pause, then the request again, which the respawned planner serves.
  ScriptedPlanner planner;
  planner.accept = {true};
  planner.serve_on_wait = 1;
  const auto out = glocal::followReplan(planner, 7, /*requested=*/false, policy(3));
  EXPECT_TRUE(out.served);
  EXPECT_EQ(out.requests, 1);
  EXPECT_EQ(planner.waits, 1);
  EXPECT_EQ(planner.pauses, (std::vector<double>{0.5}));
}

TEST(ReplanRetry, PlannerLostAfterAcceptingIsAskedAgain) {
  // Accepted, then the planner died (the wait fails): ask again after a pause.
  ScriptedPlanner planner;
  planner.accept = {false, true};
  planner.serve_on_wait = 2;
  const auto out = glocal::followReplan(planner, 7, /*requested=*/true, policy(5));
  EXPECT_TRUE(out.served);
  EXPECT_EQ(out.requests, 2);
  EXPECT_EQ(planner.pauses, (std::vector<double>{0.5, 1.0}));  // doubling
}

TEST(ReplanRetry, GivesUpAfterTheLastRetry) {
  ScriptedPlanner planner;  // never accepts, never serves
  const auto out = glocal::followReplan(planner, 7, /*requested=*/true, policy(4));
  EXPECT_FALSE(out.served);
  EXPECT_EQ(out.requests, 4);
  EXPECT_EQ(planner.pauses, (std::vector<double>{0.5, 1.0, 2.0, 4.0}));
  EXPECT_EQ(planner.waits, 1);  // only the accepted first request was waited for
}

TEST(ReplanRetry, NoRetriesMeansOneWait) {
  ScriptedPlanner planner;
  const auto out = glocal::followReplan(planner, 7, /*requested=*/true, policy(0));
  EXPECT_FALSE(out.served);
  EXPECT_EQ(out.requests, 0);
  EXPECT_TRUE(planner.pauses.empty());
}

TEST(ReplanRetry, ShutdownDuringAPauseEndsQuietly) {
  ScriptedPlanner planner;
  planner.shutting_down_after_pause = true;
  const auto out = glocal::followReplan(planner, 7, /*requested=*/false, policy(5));
  EXPECT_FALSE(out.served);
  EXPECT_EQ(out.requests, 0);
  EXPECT_EQ(planner.pauses.size(), 1u);
}

}  // namespace
