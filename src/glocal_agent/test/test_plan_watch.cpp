// PlanWatch: which of served, restarted, gone, timed out and stopping ends the wait for a
// re-plan, with plans delivered from another thread as the node's spinner delivers them.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "glocal_agent/plan_watch.h"

namespace glocal_agent {
namespace {

using Outcome = PlanWatch::Outcome;
const auto kUp = [] { return true; };

// A request accepted while the first planner (start 1, plan 0) was up.
void acceptRequest(PlanWatch& watch) {
  watch.planSeen(0, 0);
  watch.requestAccepted(watch.plannerStarts());
}

TEST(PlanWatch, APlanAlreadyInServesAtOnceAndServesEveryEarlierRequest) {
  PlanWatch watch;
  acceptRequest(watch);
  watch.planSeen(7, 12);
  EXPECT_EQ(watch.await(12, 5.0, 0.5, kUp), Outcome::Served);
  EXPECT_EQ(watch.await(5, 5.0, 0.5, kUp), Outcome::Served);
}

// The planner numbers its plans from 0 (the initial plan) up: plan 1 is the first re-plan.
TEST(PlanWatch, OnlyPlanZeroIsAStartEvenPlanOneServes) {
  PlanWatch watch;
  acceptRequest(watch);
  watch.planSeen(1, 20);
  EXPECT_EQ(watch.plannerStarts(), 1);
  EXPECT_EQ(watch.await(20, 5.0, 0.5, kUp), Outcome::Served);
}

TEST(PlanWatch, APlanForAnEarlierRequestDoesNotServeALaterOne) {
  PlanWatch watch;
  acceptRequest(watch);
  watch.planSeen(3, 11);
  EXPECT_EQ(watch.await(12, 0.05, 0.01, kUp), Outcome::TimedOut);
}

TEST(PlanWatch, APlanArrivingDuringTheWaitServesIt) {
  PlanWatch watch;
  acceptRequest(watch);
  std::thread spinner([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    watch.planSeen(2, 20);
  });
  EXPECT_EQ(watch.await(20, 5.0, 10.0, kUp), Outcome::Served);
  spinner.join();
}

TEST(PlanWatch, APlannerThatStartsAgainAfterTheRequestKnowsNothingOfIt) {
  PlanWatch watch;
  acceptRequest(watch);
  std::thread spinner([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    watch.planSeen(0, 0);  // the respawned planner's initial plan
  });
  EXPECT_EQ(watch.await(20, 5.0, 10.0, kUp), Outcome::PlannerRestarted);
  spinner.join();
}

TEST(PlanWatch, ARestartBeforeTheRequestWasSentDoesNotCount) {
  PlanWatch watch;
  watch.planSeen(0, 0);
  watch.planSeen(0, 0);                          // restarted before the request
  watch.requestAccepted(watch.plannerStarts());  // sent to the planner that is up now
  EXPECT_EQ(watch.await(20, 0.05, 0.01, kUp), Outcome::TimedOut);
}

// The probe decides, not the timeout: a gone planner ends the wait at once.
TEST(PlanWatch, APlannerSeenGoneEndsTheWaitAtTheFirstProbe) {
  PlanWatch watch;
  acceptRequest(watch);
  int probes = 0;
  EXPECT_EQ(watch.await(20, 5.0, 0.01, [&] { return ++probes, false; }), Outcome::PlannerGone);
  EXPECT_EQ(probes, 1);
}

TEST(PlanWatch, APlannerThatStaysUpIsProbedUntilTheTimeout) {
  PlanWatch watch;
  acceptRequest(watch);
  int probes = 0;
  EXPECT_EQ(watch.await(20, 0.2, 0.01, [&] { return ++probes, true; }), Outcome::TimedOut);
  EXPECT_GE(probes, 2);
}

TEST(PlanWatch, APlanThatCameWhileTheProbeRanIsNotMistakenForAGonePlanner) {
  PlanWatch watch;
  acceptRequest(watch);
  // The plan arrives during the probe, and the planner exits right after sending it.
  EXPECT_EQ(watch.await(20, 5.0, 0.01, [&] { return watch.planSeen(4, 20), false; }), Outcome::Served);
}

TEST(PlanWatch, StoppingEndsAWaitAndEveryPause) {
  PlanWatch watch;
  acceptRequest(watch);
  std::thread node([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    watch.stop();
  });
  EXPECT_EQ(watch.await(20, 5.0, 10.0, kUp), Outcome::Stopping);
  node.join();
  EXPECT_FALSE(watch.pause(5.0));
}

TEST(PlanWatch, APauseLastsItsTimeWhenNobodyStops) {
  PlanWatch watch;
  const auto start = std::chrono::steady_clock::now();
  EXPECT_TRUE(watch.pause(0.05));
  EXPECT_GE(std::chrono::steady_clock::now() - start, std::chrono::milliseconds(50));
}

}  // namespace
}  // namespace glocal_agent
