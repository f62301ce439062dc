#include <gtest/gtest.h>

#include "glocal_core/mission_error.h"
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
