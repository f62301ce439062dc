// Message <-> core conversions. progressFromWorld builds every re-plan's input, so each field it
// reads from a world state is checked against a hand-built mission state.
#include <gtest/gtest.h>

#include <cmath>

#include "glocal_core/mission_error.h"
#include "glocal_ros/conversions.h"
#include "glocal_ros/map_messages.h"

using namespace glocal_ros;

namespace {
glocal::Mission mission() {
  glocal::Mission m;
  m.name = "conv";
  m.v_max = 10.0;
  m.capabilities = {"c"};
  m.agents = {{"a0", {0, 0}, 0b1}, {"a1", {10, 0}, 0b1}, {"a2", {20, 0}, 0b1}};
  m.tasks = {{"t0", {1, 1}, 0, 4.0}, {"t1", {2, 2}, 0, 4.0}, {"t2", {3, 3}, 0, 4.0}};
  return m;
}

glocal_msgs::AgentState state(const std::string& agent, double x, double y, std::uint8_t mode,
                              const std::string& current = "", double work = 0.0) {
  glocal_msgs::AgentState s;
  s.agent = agent;
  s.x = x;
  s.y = y;
  s.state = mode;
  s.current_task = current;
  s.work_done_s = work;
  return s;
}

glocal_msgs::WorldState world() {
  glocal_msgs::WorldState w;
  w.agents = {state("a0", 5, 6, glocal_msgs::AgentState::EXECUTE, "t0", 2.5),
              state("a1", 7, 8, glocal_msgs::AgentState::BROKEN),
              state("a2", 9, 1, glocal_msgs::AgentState::EXECUTE, "t2", 0.0)};
  w.completed_tasks = {"t1"};
  w.broken_agents = {"a1"};
  return w;
}
}  // namespace

TEST(ProgressFromWorld, PositionsBrokenAgentsAndCompletedTasks) {
  const auto m = mission();
  const glocal::MissionProgress p = progressFromWorld(m, world(), false);
  ASSERT_EQ(p.agents.size(), 3u);
  EXPECT_EQ(p.agents[0].position.x, 5.0);
  EXPECT_EQ(p.agents[0].position.y, 6.0);
  EXPECT_EQ(p.agents[2].position.x, 9.0);
  EXPECT_FALSE(p.agents[0].broken);
  EXPECT_TRUE(p.agents[1].broken);
  EXPECT_FALSE(p.agents[2].broken);
  EXPECT_EQ(p.completed, (std::vector<bool>{false, true, false}));
  EXPECT_EQ(p.agents[0].task_in_progress, -1);  // not kept unless asked
}

TEST(ProgressFromWorld, KeepsOnlyTasksWhoseWorkHasStarted) {
  const auto m = mission();
  const glocal::MissionProgress p = progressFromWorld(m, world(), true);
  EXPECT_EQ(p.agents[0].task_in_progress, 0);
  EXPECT_EQ(p.agents[0].work_done_s, 2.5);
  EXPECT_EQ(p.agents[2].task_in_progress, -1);  // still travelling to t2: re-planned freely
}

TEST(ProgressFromWorld, BrokenListAloneMarksAnAgentBroken) {
  const auto m = mission();
  auto w = world();
  w.agents[1].state = glocal_msgs::AgentState::IDLE;  // only broken_agents says so
  EXPECT_TRUE(progressFromWorld(m, w, false).agents[1].broken);
}

TEST(ProgressFromWorld, UnknownNamesAreErrors) {
  const auto m = mission();
  auto w = world();
  w.completed_tasks.push_back("t9");
  EXPECT_THROW(progressFromWorld(m, w, false), glocal::MissionError);
  w = world();
  w.agents[0].agent = "ghost";
  EXPECT_THROW(progressFromWorld(m, w, false), glocal::MissionError);
  w = world();
  w.broken_agents.push_back("ghost");
  EXPECT_THROW(progressFromWorld(m, w, false), glocal::MissionError);
}

TEST(PlanMessages, RoundTripKeepsEveryAgentsOrder) {
  const auto m = mission();
  glocal::Plan plan;
  plan.assignments = {{2, 0}, {}, {1}};
  plan.makespan_s = 12.5;
  const glocal_msgs::Plan msg = planToMsg(m, plan);
  EXPECT_EQ(msg.makespan_s, 12.5);
  ASSERT_EQ(msg.assignments.size(), 3u);
  EXPECT_EQ(msg.assignments[0].tasks, (std::vector<std::string>{"t2", "t0"}));
  EXPECT_EQ(assignmentsFromMsg(m, msg), plan.assignments);
}

TEST(PlanMessages, AgentsMissingFromTheMessageGetNoTasks) {
  const auto m = mission();
  glocal_msgs::Plan msg;
  glocal_msgs::Assignment a;
  a.agent = "a2";
  a.tasks = {"t1"};
  msg.assignments.push_back(a);
  EXPECT_EQ(assignmentsFromMsg(m, msg), (std::vector<std::vector<int>>{{}, {}, {1}}));
}

TEST(TaskNames, UnknownTaskNamesTheContext) {
  const auto m = mission();
  EXPECT_EQ(taskIndices(m, {"t2", "t0"}, "ctx"), (std::vector<int>{2, 0}));
  try {
    taskIndices(m, {"nope"}, "agent_state a0");
    FAIL() << "accepted";
  } catch (const glocal::MissionError& e) {
    EXPECT_NE(std::string(e.what()).find("agent_state a0"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("nope"), std::string::npos) << e.what();
  }
}

// A map with no symmetry: 3 x 2 cells, only (2, 1) — right column, top row — blocked. The message
// is row-major from the bottom row, as map_server's: index row * width + col.
TEST(MapMessages, AnOccupancyGridIsRowMajorFromTheBottomRow) {
  glocal::GridMap map;
  map.width = 3;
  map.height = 2;
  map.resolution = 0.05;
  map.origin = {-1.5, 2.0};
  map.blocked = {0, 0, 0, 0, 0, 1};
  const nav_msgs::OccupancyGrid msg = occupancyGridMsg(map, ros::Time(7, 0));
  EXPECT_EQ(msg.header.frame_id, "map");
  EXPECT_EQ(msg.header.stamp, ros::Time(7, 0));
  EXPECT_EQ(msg.info.width, 3u);
  EXPECT_EQ(msg.info.height, 2u);
  EXPECT_FLOAT_EQ(msg.info.resolution, 0.05f);
  EXPECT_EQ(msg.info.origin.position.x, -1.5);
  EXPECT_EQ(msg.info.origin.position.y, 2.0);
  EXPECT_EQ(msg.info.origin.orientation.w, 1.0);
  const std::vector<std::int8_t> expected = {0, 0, 0, 0, 0, 100};
  EXPECT_EQ(msg.data, expected);
}

TEST(MapMessages, ARobotPoseIsTheFrameMapToItsBaseFootprint) {
  const geometry_msgs::TransformStamped pose = robotPoseMsg("agent_3", {2.5, -1.0}, M_PI / 2.0, ros::Time(3, 0));
  EXPECT_EQ(pose.header.frame_id, "map");
  EXPECT_EQ(pose.child_frame_id, "agent_3/base_footprint");
  EXPECT_EQ(pose.header.stamp, ros::Time(3, 0));
  EXPECT_EQ(pose.transform.translation.x, 2.5);
  EXPECT_EQ(pose.transform.translation.y, -1.0);
  EXPECT_DOUBLE_EQ(pose.transform.rotation.z, std::sqrt(0.5));  // 90 degrees about z
  EXPECT_DOUBLE_EQ(pose.transform.rotation.w, std::sqrt(0.5));
}
