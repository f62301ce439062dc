#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "glocal_core/mission_error.h"
#include "glocal_core/plan.h"
#include "test_helpers.h"

using namespace glocal;

TEST(PlanIo, RoundTripAndMakespan) {
  const Mission m = glocal_test::lineWorld();
  const PlanningProblem p = initialProblem(m);
  const Plan plan = planFromRoutes(m, p, {{0, 1}, {2}}, PlannerInfo{500, 5000, 3, 0.5, "paper"});
  EXPECT_DOUBLE_EQ(plan.makespan_s, 15.0);
  const std::string path = ::testing::TempDir() + "glocal_plan.yaml";
  savePlan(m, plan, path);
  const Plan again = loadPlan(m, path);
  EXPECT_EQ(again.assignments, plan.assignments);
  EXPECT_DOUBLE_EQ(again.makespan_s, 15.0);
  EXPECT_EQ(again.planner.seed, 3u);
  EXPECT_DOUBLE_EQ(planMakespan(m, again), 15.0);
  std::remove(path.c_str());
}

TEST(PlanIo, FixedTaskComesFirst) {
  const Mission m = glocal_test::lineWorld();
  MissionProgress progress = startProgress(m);
  progress.agents[1].task_in_progress = 2;
  const PlanningProblem p = replanningProblem(m, progress);
  const Plan plan = planFromRoutes(m, p, {{0}, {1}}, PlannerInfo{});
  EXPECT_EQ(plan.assignments[1], (std::vector<int>{2, 1}));
}

TEST(PlanIo, RejectsCapabilityViolation) {
  const Mission m = glocal_test::lineWorld();
  const std::string path = ::testing::TempDir() + "glocal_bad_plan.yaml";
  std::ofstream(path) << "mission: line\nmakespan: 1\nassignments: {agent_a: [t0, t1, t2], agent_b: []}\n";
  try {
    loadPlan(m, path);
    FAIL();
  } catch (const MissionError& e) {
    EXPECT_EQ(e.field(), "assignments.agent_a");
    EXPECT_EQ(e.value(), "t2");
  }
  std::remove(path.c_str());
}
