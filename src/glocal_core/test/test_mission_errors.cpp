// Every kind of bad mission input gets a MissionError naming the file, the field and the value.
#include <gtest/gtest.h>

#include <string>

#include "glocal_core/mission_error.h"
#include "glocal_core/mission_io.h"

using namespace glocal;

namespace {
const std::string kGood =
    "mission: {name: m, v_max: 10.0}\n"
    "capabilities: [camera, sonar]\n"
    "agents:\n"
    "  - {name: a0, position: [0, 0], capabilities: [camera]}\n"
    "  - {name: a1, position: [5, 5], capabilities: [camera, sonar]}\n"
    "tasks:\n"
    "  - {name: t0, position: [1, 2], capability: camera, duration: 3}\n"
    "  - {name: t1, position: [4, 2], capability: sonar, duration: 0}\n";

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

struct BadCase {
  const char* what;
  std::string yaml;
  std::string field;
  std::string value;
};

void expectError(const BadCase& c) {
  try {
    parseMission(c.yaml, "bad.yaml");
    ADD_FAILURE() << c.what << ": no error";
  } catch (const MissionError& e) {
    EXPECT_EQ(e.file(), "bad.yaml") << c.what;
    EXPECT_EQ(e.field(), c.field) << c.what << ": " << e.what();
    EXPECT_EQ(e.value(), c.value) << c.what << ": " << e.what();
    const std::string message = e.what();
    EXPECT_NE(message.find("bad.yaml"), std::string::npos) << message;
    EXPECT_NE(message.find(c.field), std::string::npos) << message;
  }
}
}  // namespace

TEST(MissionErrors, GoodMissionParses) { EXPECT_NO_THROW(parseMission(kGood, "good.yaml")); }

TEST(MissionErrors, MalformedYaml) {
  try {
    parseMission("mission: {name: [unclosed\n", "bad.yaml");
    FAIL();
  } catch (const MissionError& e) {
    EXPECT_EQ(e.field(), "(syntax)");
    EXPECT_NE(std::string(e.what()).find("line"), std::string::npos);
  }
}

TEST(MissionErrors, EveryBadInputNamesFieldAndValue) {
  const std::vector<BadCase> cases = {
      {"document is a list", "- 1\n", "(document)", "[1]"},
      {"missing mission", replace(kGood, "mission: {name: m, v_max: 10.0}\n", ""), "mission", ""},
      {"missing name", replace(kGood, "name: m, ", ""), "mission.name", ""},
      {"v_max wrong type", replace(kGood, "v_max: 10.0", "v_max: fast"), "mission.v_max", "fast"},
      {"v_max zero", replace(kGood, "v_max: 10.0", "v_max: 0"), "mission.v_max", "0"},
      {"return_to_start wrong type", replace(kGood, "v_max: 10.0", "return_to_start: maybe"),
       "mission.return_to_start", "maybe"},
      {"unknown top-level key", kGood + "extra: 1\n", "extra", "1"},
      {"capabilities not a list", replace(kGood, "[camera, sonar]", "camera"), "capabilities", "camera"},
      {"duplicate capability", replace(kGood, "[camera, sonar]", "[camera, sonar, camera]"), "capabilities[2]",
       "camera"},
      {"no agents", replace(replace(kGood, "  - {name: a0, position: [0, 0], capabilities: [camera]}\n", ""),
                            "  - {name: a1, position: [5, 5], capabilities: [camera, sonar]}\n", ""),
       "agents", ""},
      {"duplicate agent", replace(kGood, "name: a1", "name: a0"), "agents[1].name", "a0"},
      {"invalid ROS name", replace(kGood, "name: a1", "name: 1robot"), "agents[1].name", "1robot"},
      {"position wrong arity", replace(kGood, "position: [0, 0]", "position: [0]"), "agents[0].position", "[0]"},
      {"coordinate not a number", replace(kGood, "position: [0, 0]", "position: [0, north]"),
       "agents[0].position[1]", "north"},
      {"non-finite coordinate", replace(kGood, "position: [1, 2]", "position: [.nan, 2]"), "tasks[0].position",
       "[nan, 2]"},
      {"infinite coordinate", replace(kGood, "position: [0, 0]", "position: [.inf, 0]"), "agents[0].position",
       "[inf, 0]"},
      {"unknown agent capability", replace(kGood, "capabilities: [camera]}", "capabilities: [laser]}"),
       "agents[0].capabilities[0]", "laser"},
      {"unknown task capability", replace(kGood, "capability: camera", "capability: laser"), "tasks[0].capability",
       "laser"},
      {"two capabilities for a task", replace(kGood, "capability: camera", "capability: [camera, sonar]"),
       "tasks[0].capability", "[camera, sonar]"},
      {"missing duration", replace(kGood, ", duration: 3", ""), "tasks[0].duration", ""},
      {"negative duration", replace(kGood, "duration: 3", "duration: -1"), "tasks[0].duration", "-1"},
      {"duplicate task", replace(kGood, "name: t1", "name: t0"), "tasks[1].name", "t0"},
      {"unknown task field", replace(kGood, "duration: 0}", "duration: 0, priority: 2}"), "tasks[1].priority", "2"},
      {"task no agent can do", replace(kGood, "capabilities: [camera, sonar]}", "capabilities: [camera]}"),
       "tasks[1].capability", "sonar"},
  };
  for (const auto& c : cases) expectError(c);
}

TEST(MissionErrors, MissingFileNamesThePath) {
  try {
    loadMission("/nonexistent/mission.yaml");
    FAIL();
  } catch (const MissionError& e) {
    EXPECT_EQ(e.file(), "/nonexistent/mission.yaml");
  }
}
