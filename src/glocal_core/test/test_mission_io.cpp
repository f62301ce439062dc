#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "glocal_core/mission_io.h"
#include "test_helpers.h"

using namespace glocal;

namespace {
void expectSameMission(const Mission& a, const Mission& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.v_max, b.v_max);
  EXPECT_EQ(a.return_to_start, b.return_to_start);
  EXPECT_EQ(a.capabilities, b.capabilities);
  ASSERT_EQ(a.agents.size(), b.agents.size());
  for (std::size_t i = 0; i < a.agents.size(); ++i) {
    EXPECT_EQ(a.agents[i].name, b.agents[i].name);
    EXPECT_EQ(a.agents[i].position.x, b.agents[i].position.x);
    EXPECT_EQ(a.agents[i].position.y, b.agents[i].position.y);
    EXPECT_EQ(a.agents[i].capabilities, b.agents[i].capabilities);
  }
  ASSERT_EQ(a.tasks.size(), b.tasks.size());
  for (std::size_t i = 0; i < a.tasks.size(); ++i) {
    EXPECT_EQ(a.tasks[i].name, b.tasks[i].name);
    EXPECT_EQ(a.tasks[i].position.x, b.tasks[i].position.x);
    EXPECT_EQ(a.tasks[i].position.y, b.tasks[i].position.y);
    EXPECT_EQ(a.tasks[i].capability, b.tasks[i].capability);
    EXPECT_EQ(a.tasks[i].duration_s, b.tasks[i].duration_s);
  }
}
}  // namespace

TEST(MissionIo, ParsesTheDesignExample) {
  const Mission m = parseMission(R"(
mission:
  name: problem_1
  v_max: 10.0
  return_to_start: false
capabilities: [camera, gripper, sonar]
agents:
  - name: agent_0
    position: [120.0, 40.0]
    capabilities: [camera, sonar]
tasks:
  - name: task_0
    position: [510.0, 300.0]
    capability: camera
    duration: 30.0
)", "example.yaml");
  EXPECT_EQ(m.name, "problem_1");
  EXPECT_EQ(m.agents[0].capabilities, 0b101u);
  EXPECT_EQ(m.tasks[0].capability, 0);
  EXPECT_EQ(m.tasks[0].duration_s, 30.0);
}

TEST(MissionIo, DefaultsForOptionalHeaderFields) {
  const Mission m = parseMission(
      "mission: {name: x}\ncapabilities: [c]\nagents: [{name: a, position: [0, 0], capabilities: [c]}]\n"
      "tasks: [{name: t, position: [1, 1], capability: c, duration: 0}]\n",
      "min.yaml");
  EXPECT_EQ(m.v_max, 10.0);
  EXPECT_FALSE(m.return_to_start);
}

TEST(MissionIo, RoundTripThroughText) {
  Mission original = glocal_test::lineWorld(true);
  original.tasks[0].position = {0.1, 1.0 / 3.0};  // not exactly representable in short decimals
  const Mission again = parseMission(missionToYaml(original), "roundtrip.yaml");
  expectSameMission(original, again);
}

TEST(MissionIo, RoundTripThroughFile) {
  const Mission original = glocal_test::lineWorld();
  const std::string path = ::testing::TempDir() + "glocal_roundtrip.yaml";
  saveMission(original, path);
  expectSameMission(original, loadMission(path));
  std::remove(path.c_str());
}

TEST(MissionIo, CommittedBenchmarkMissionsLoad) {
  for (const char* name : {"problem_1", "problem_2", "problem_3"}) {
    const Mission m = loadMission(std::string(GLOCAL_MISSIONS_DIR) + "/" + name + ".yaml");
    EXPECT_EQ(m.name, name);
    EXPECT_EQ(m.agents.size(), 10u);
  }
}
