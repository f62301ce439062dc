// The fleet stand-in's core: a goal is driven along the map's free path at the robot's speed and
// ends exactly on it after the path length / speed; goals off the map or cut off are refused; a
// new goal replaces the old, a cancel stops the robot; the three injectable faults.
#include <gtest/gtest.h>

#include <cmath>

#include "glocal_core/grid_travel.h"
#include "glocal_fleet/fleet_sim.h"

using namespace glocal_fleet;

namespace {
// 5 x 3 cells of 1 m, a wall in the middle row with the ends open (a U), and a cut-off cell (4, 2)
// is not: the right column is open. Two robots at (0,0) and (4,0), 1 m/s.
glocal::Mission uMission() {
  glocal::GridMap map;
  map.width = 5;
  map.height = 3;
  map.blocked = {0, 0, 0, 0, 0, /**/ 0, 1, 1, 1, 0, /**/ 0, 0, 0, 0, 0};
  glocal::Mission m;
  m.name = "u";
  m.v_max = 1.0;
  m.capabilities = {"c"};
  m.agents = {{"r0", {0.5, 0.5}, 1}, {"r1", {4.5, 0.5}, 1}};
  m.tasks = {{"t0", {2.5, 2.5}, 0, 1.0}};
  m.map = std::make_shared<const glocal::GridTravel>(glocal::MapSource{}, map);
  return m;
}

// Steps of dt until robot r's goal ends; the time it took.
double driveUntilDone(FleetSim& sim, int r, double dt, std::vector<GoalEvent>* events = nullptr) {
  double t = 0.0;
  for (int i = 0; i < 100000 && sim.hasGoal(r); ++i) {
    for (const auto& e : sim.step(dt)) {
      if (events) events->push_back(e);
    }
    t += dt;
  }
  return t;
}
}  // namespace

TEST(FleetSim, AGoalIsDrivenAlongTheFreePathAtTheRobotsSpeed) {
  const glocal::Mission m = uMission();
  FleetSim sim(m);
  std::string why;
  ASSERT_TRUE(sim.setGoal(0, {2.5, 2.5}, why)) << why;
  std::vector<GoalEvent> events;
  // Up the left column and along the top row: 4 m at 1 m/s, in steps of 1/8 s (exact in binary,
  // so the last step ends on the goal, not a rounding error short of it).
  EXPECT_EQ(driveUntilDone(sim, 0, 0.125, &events), 4.0);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].robot, 0);
  EXPECT_EQ(events[0].end, GoalEnd::Succeeded);
  EXPECT_EQ(sim.reportedPose(0).x, 2.5);
  EXPECT_EQ(sim.reportedPose(0).y, 2.5);
  EXPECT_NEAR(sim.reportedYaw(0), 0.0, 1e-12);  // last driven along +x
  EXPECT_EQ(sim.reportedPose(1).x, 4.5);        // the other robot had no goal
}

TEST(FleetSim, GoalsNoRobotCanReachAreRefused) {
  const glocal::Mission m = uMission();
  FleetSim sim(m);
  std::string why;
  EXPECT_FALSE(sim.setGoal(0, {2.5, 1.5}, why));  // on the wall
  EXPECT_EQ(why, "the goal is off the map or on an obstacle");
  EXPECT_FALSE(sim.setGoal(0, {7.0, 0.5}, why));  // off the map
  EXPECT_FALSE(sim.setGoal(0, {NAN, 0.5}, why));
  EXPECT_FALSE(sim.hasGoal(0));
}

TEST(FleetSim, ANewGoalReplacesTheOldAndACancelStops) {
  const glocal::Mission m = uMission();
  FleetSim sim(m);
  std::string why;
  ASSERT_TRUE(sim.setGoal(0, {2.5, 2.5}, why));
  for (int i = 0; i < 4; ++i) sim.step(0.125);  // 0.5 m up the left column
  EXPECT_EQ(sim.reportedPose(0).y, 1.0);
  ASSERT_TRUE(sim.setGoal(0, {3.5, 0.5}, why));  // back down and along the bottom: 0.5 + 3 m
  EXPECT_EQ(driveUntilDone(sim, 0, 0.125), 3.5);
  EXPECT_EQ(sim.reportedPose(0).x, 3.5);
  ASSERT_TRUE(sim.setGoal(0, {0.5, 0.5}, why));
  sim.step(0.5);
  sim.cancel(0);
  const glocal::Vec2 stopped = sim.reportedPose(0);
  EXPECT_NEAR(stopped.x, 3.0, 1e-12);
  sim.step(1.0);
  EXPECT_EQ(sim.reportedPose(0).x, stopped.x);
  EXPECT_EQ(sim.speedNow(0), 0.0);
}

TEST(FleetSim, InjectedFaults) {
  const glocal::Mission m = uMission();
  // r0 stops at 0.5 s; r1's goal is aborted at 0.25 s, and its pose freezes at 0.375 s. A fault
  // takes effect at the start of the step that reaches its time.
  FleetSim sim(m, {{0, FaultKind::Stop, 0.5}, {1, FaultKind::Abort, 0.25}, {1, FaultKind::Freeze, 0.375}});
  std::string why;
  ASSERT_TRUE(sim.setGoal(0, {2.5, 2.5}, why));
  ASSERT_TRUE(sim.setGoal(1, {4.5, 2.5}, why));
  std::vector<GoalEvent> events;
  for (int i = 0; i < 8; ++i) {
    for (const auto& e : sim.step(0.125)) events.push_back(e);
  }
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].robot, 1);
  EXPECT_EQ(events[0].end, GoalEnd::Aborted);
  EXPECT_TRUE(sim.hasGoal(0));                    // stopped: its goal never ends
  EXPECT_EQ(sim.reportedPose(0).y, 0.5 + 0.375);  // three steps, then the stop at 0.5 s
  for (int i = 0; i < 100; ++i) sim.step(0.125);
  EXPECT_TRUE(sim.hasGoal(0));
  EXPECT_EQ(sim.reportedPose(0).y, 0.875);
  // r1: a new goal drives it, but its reported pose stays where it froze.
  ASSERT_TRUE(sim.setGoal(1, {4.5, 2.5}, why));
  const glocal::Vec2 frozen = sim.reportedPose(1);
  EXPECT_TRUE(sim.poseFrozen(1));
  EXPECT_EQ(frozen.y, 0.625);                       // one step before the abort
  EXPECT_EQ(driveUntilDone(sim, 1, 0.125), 1.875);  // from y 0.625 up to 2.5
  EXPECT_EQ(sim.reportedPose(1).x, frozen.x);
  EXPECT_EQ(sim.reportedPose(1).y, frozen.y);
}

TEST(FleetSim, AnAbortWithoutAGoalHitsTheNextGoal) {
  const glocal::Mission m = uMission();
  FleetSim sim(m, {{0, FaultKind::Abort, 0.0}});
  sim.step(0.125);
  std::string why;
  ASSERT_TRUE(sim.setGoal(0, {2.5, 2.5}, why));
  const auto events = sim.step(0.125);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].end, GoalEnd::Aborted);
  EXPECT_EQ(sim.reportedPose(0).y, 0.5);  // not moved
}

TEST(FleetSim, SeveralAbortsAtOnceHitAsManyGoalsInARowThenGoalsSucceedAgain) {
  const glocal::Mission m = uMission();
  FleetSim sim(m, {{0, FaultKind::Abort, 0.0}, {0, FaultKind::Abort, 0.0}, {0, FaultKind::Abort, 0.0}});
  std::string why;
  ASSERT_TRUE(sim.setGoal(0, {2.5, 2.5}, why));
  ASSERT_EQ(sim.step(0.125).size(), 1u);  // the goal under way, then two more to come
  for (int k = 0; k < 2; ++k) {
    ASSERT_TRUE(sim.setGoal(0, {2.5, 2.5}, why));
    const auto events = sim.step(0.125);
    ASSERT_EQ(events.size(), 1u) << "goal " << k + 2;
    EXPECT_EQ(events[0].end, GoalEnd::Aborted);
  }
  // The fourth drives, from where it stood: up 2 m around the wall, then 2 m across, at 1 m/s.
  ASSERT_TRUE(sim.setGoal(0, {2.5, 2.5}, why));
  EXPECT_EQ(driveUntilDone(sim, 0, 0.125), 4.0);
}

TEST(FleetSim, FaultsAreReadFromTheirTextOrRefusedNamingIt) {
  const glocal::Mission m = uMission();
  const Fault f = parseFault(m, "r1:freeze@2.5");
  EXPECT_EQ(f.robot, 1);
  EXPECT_EQ(f.kind, FaultKind::Freeze);
  EXPECT_EQ(f.at_s, 2.5);
  EXPECT_EQ(parseFault(m, "r0:stop@0").kind, FaultKind::Stop);
  EXPECT_EQ(parseFault(m, "r0:abort@1").kind, FaultKind::Abort);
  const auto error = [&](const std::string& text) {
    try {
      parseFault(m, text);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error("r9:stop@1").find("fault 'r9:stop@1': no robot 'r9' in the mission"), std::string::npos);
  EXPECT_NE(error("r0:explode@1").find("unknown kind 'explode'"), std::string::npos);
  EXPECT_NE(error("r0:stop@-1").find("'-1' is not a time >= 0 s"), std::string::npos);
  EXPECT_NE(error("r0:stop@1s").find("'1s' is not a time"), std::string::npos);
  EXPECT_NE(error("r0-stop").find("not ROBOT:KIND@SECONDS"), std::string::npos);
}
