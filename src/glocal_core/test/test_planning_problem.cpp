#include <gtest/gtest.h>

#include "glocal_core/mission_error.h"
#include "glocal_core/precedence.h"
#include "glocal_core/routes.h"
#include "test_helpers.h"

using namespace glocal;

TEST(PlanningProblem, InitialHasEveryAgentAndTask) {
  const PlanningProblem p = initialProblem(glocal_test::lineWorld());
  ASSERT_EQ(p.agents.size(), 2u);
  ASSERT_EQ(p.tasks.size(), 3u);
  EXPECT_EQ(p.agents[1].start.x, 100.0);
  EXPECT_EQ(p.agents[0].ready_time_s, 0.0);
}

TEST(PlanningProblem, ReplanExcludesBrokenAgentsAndFinishedTasks) {
  const Mission m = glocal_test::lineWorld();
  MissionProgress progress = startProgress(m);
  progress.agents[0].broken = true;
  progress.agents[1].position = {50, 0};
  progress.completed[1] = true;
  const PlanningProblem p = replanningProblem(m, progress);
  ASSERT_EQ(p.agents.size(), 1u);
  EXPECT_EQ(p.agents[0].mission_index, 1);
  EXPECT_EQ(p.agents[0].start.x, 50.0);
  EXPECT_EQ(p.agents[0].home.x, 100.0);
  ASSERT_EQ(p.tasks.size(), 2u);
  EXPECT_EQ(p.tasks[0].mission_index, 0);
  EXPECT_EQ(p.tasks[1].mission_index, 2);
}

TEST(PlanningProblem, TaskInProgressStaysWithItsOwner) {
  const Mission m = glocal_test::lineWorld();
  MissionProgress progress = startProgress(m);
  progress.agents[1].position = {100, 20};  // 30 m from t2, 4 s of its 10 s work done
  progress.agents[1].task_in_progress = 2;
  progress.agents[1].work_done_s = 4.0;
  const PlanningProblem p = replanningProblem(m, progress);
  ASSERT_EQ(p.tasks.size(), 2u);  // t2 is not re-planned
  EXPECT_EQ(p.agents[1].fixed_task, 2);
  EXPECT_DOUBLE_EQ(p.agents[1].ready_time_s, 3.0 + 6.0);
  EXPECT_EQ(p.agents[1].start.y, 50.0);
  const TravelTable table(p);
  EXPECT_DOUBLE_EQ(routeTime(p, table, 1, Route{}), 9.0);
}

TEST(PlanningProblem, InfeasibleWhenNoLiveAgentHasTheCapability) {
  const Mission m = glocal_test::lineWorld();
  MissionProgress progress = startProgress(m);
  progress.agents[1].broken = true;  // the only sonar agent
  EXPECT_THROW(replanningProblem(m, progress), MissionError);
  progress.completed[2] = true;      // ... unless the sonar task is already done
  EXPECT_NO_THROW(replanningProblem(m, progress));
}

namespace {
// lineWorld with t0 before t1 before t2: one group, which only agent_b (camera and sonar) can do.
Mission chainWorld() {
  Mission m = glocal_test::lineWorld();
  m.tasks[0].before = {1};
  m.tasks[1].before = {2};
  return m;
}
}  // namespace

TEST(PlanningProblem, PrecedenceAndTheObjectiveCarryIntoTheProblem) {
  Mission m = chainWorld();
  m.depots = {{5, 5}};
  m.objective = {1.0, 0.1};
  m.agents[0].speed = 2.0;
  const PlanningProblem p = initialProblem(m);
  EXPECT_EQ(p.tasks[0].before, std::vector<int>{1});
  EXPECT_EQ(p.tasks[1].before, std::vector<int>{2});
  EXPECT_TRUE(p.tasks[2].before.empty());
  EXPECT_EQ(p.depots.size(), 1u);
  EXPECT_EQ(p.sum_weight, 0.1);
  EXPECT_EQ(p.speedOf(0), 2.0);
  EXPECT_EQ(p.speedOf(1), 10.0);
  EXPECT_FALSE(p.isPaperProblem());
  EXPECT_TRUE(initialProblem(glocal_test::lineWorld()).isPaperProblem());
}

TEST(PlanningProblem, ACompletedPredecessorIsSatisfied) {
  const Mission m = chainWorld();
  MissionProgress progress = startProgress(m);
  progress.completed[0] = true;
  const PlanningProblem p = replanningProblem(m, progress);
  ASSERT_EQ(p.tasks.size(), 2u);  // t1, t2 as planning tasks 0, 1
  EXPECT_EQ(p.tasks[0].before, std::vector<int>{1});
  EXPECT_EQ(p.tasks[0].pinned_agent, -1);
  EXPECT_EQ(p.tasks[1].pinned_agent, -1);
}

TEST(PlanningProblem, ASuccessorOfATaskInProgressIsBoundToItsAgent) {
  const Mission m = chainWorld();
  MissionProgress progress = startProgress(m);
  progress.agents[1].task_in_progress = 0;  // agent_b (planning agent 1) is on its way to t0
  const PlanningProblem p = replanningProblem(m, progress);
  ASSERT_EQ(p.tasks.size(), 2u);
  EXPECT_EQ(p.tasks[0].mission_index, 1);
  EXPECT_EQ(p.tasks[0].pinned_agent, 1);
  EXPECT_EQ(p.tasks[0].before, std::vector<int>{1});
}

TEST(PlanningProblem, AGroupNoLiveAgentCanDoIsInfeasible) {
  const Mission m = chainWorld();
  MissionProgress progress = startProgress(m);
  progress.agents[0].task_in_progress = 0;  // agent_a has t0, so t1 and t2 are bound to it: no sonar
  try {
    replanningProblem(m, progress);
    FAIL() << "a group bound to an agent that cannot do it was accepted";
  } catch (const MissionError& e) {
    EXPECT_NE(std::string(e.what()).find("t1, t2"), std::string::npos) << e.what();
  }
}

// Capability 0 (camera) is the first bit of the live mask: with agent_a (camera) broken and
// agent_b given sonar only, no live agent has a camera, and t0 and t1 need one.
TEST(PlanningProblem, InfeasibleWhenNoLiveAgentHasCapabilityZero) {
  Mission m = glocal_test::lineWorld();
  m.agents[1].capabilities = 0b10;
  MissionProgress progress = startProgress(m);
  progress.agents[0].broken = true;
  try {
    replanningProblem(m, progress);
    FAIL() << "tasks needing a camera were accepted with no live camera";
  } catch (const MissionError& e) {
    EXPECT_NE(std::string(e.what()).find("camera"), std::string::npos) << e.what();
  }
}

// t0 -> t2 only: agent_a (planning agent 0, camera only) has t0 in progress, so t2 alone is bound
// to it, and agent_a cannot do t2 (sonar). A lone bound task is checked like a group.
TEST(PlanningProblem, ALoneTaskBoundToAnAgentThatCannotDoItIsInfeasible) {
  Mission m = glocal_test::lineWorld();
  m.tasks[0].before = {2};
  MissionProgress progress = startProgress(m);
  progress.agents[0].task_in_progress = 0;
  try {
    replanningProblem(m, progress);
    FAIL() << "t2, bound to agent_a that has no sonar, was accepted";
  } catch (const MissionError& e) {
    EXPECT_NE(std::string(e.what()).find("t2"), std::string::npos) << e.what();
  }
  progress.agents[0].task_in_progress = -1;
  progress.agents[1].task_in_progress = 0;  // agent_b has sonar: t2 bound to it is fine
  EXPECT_EQ(replanningProblem(m, progress).tasks.size(), 2u);
}

// a -> b and a -> c: linked while a is pending; once a is done, b and c are two units, as they are
// two groups of the re-planning problem (pairs count only between uncompleted tasks).
TEST(Precedence, UnitsFollowThePairsBetweenUncompletedTasks) {
  Mission m = glocal_test::lineWorld();
  m.tasks[0].before = {1, 2};
  const PrecedenceGroups groups = missionGroups(m);
  std::vector<bool> done(3, false);
  EXPECT_EQ(pendingUnit(groups, 1, done), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(unitHeads(groups, {2, 1}, done), std::vector<int>{0});
  done[0] = true;
  EXPECT_EQ(pendingUnit(groups, 1, done), std::vector<int>{1});
  EXPECT_EQ(pendingUnit(groups, 2, done), std::vector<int>{2});
  EXPECT_EQ(unitHeads(groups, {2, 1}, done), (std::vector<int>{2, 1}));
  EXPECT_EQ(pendingUnit(groups, 0, done), (std::vector<int>{1, 2}));  // what is left of a's unit
  MissionProgress progress = startProgress(m);
  progress.completed[0] = true;
  const PlanningProblem p = replanningProblem(m, progress);
  EXPECT_EQ(precedenceGroups(p, "test").size(), 2u);
}

// The checker every planner test trusts: a pair whose predecessor is in no route, or a pinned task
// in no route, is broken, whichever agent the other task is on. Tasks 0 -> 1, task 2 pinned to
// agent 0; two agents.
TEST(Precedence, ATaskInNoRouteBreaksItsPairsAndItsPin) {
  PlanningProblem p;
  p.tasks.resize(3);
  p.tasks[0].before = {1};
  p.tasks[2].pinned_agent = 0;
  p.agents.resize(2);
  using Broken = std::vector<std::pair<int, int>>;
  EXPECT_EQ(brokenPrecedence(p, {{0, 1, 2}, {}}), Broken{});
  EXPECT_EQ(brokenPrecedence(p, {{1, 0, 2}, {}}), (Broken{{0, 1}}));
  EXPECT_EQ(brokenPrecedence(p, {{2}, {0, 1}}), Broken{});
  EXPECT_EQ(brokenPrecedence(p, {{1}, {}}), (Broken{{0, 1}, {2, -1}}));  // 0 and 2 in no route
  EXPECT_EQ(brokenPrecedence(p, {{2}, {1}}), (Broken{{0, 1}}));
}
