// CommandLine: the tools' option table parses what it lists, names a bad value as typed, and
// refuses what it does not list.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "glocal_core/command_line.h"

namespace glocal {
namespace {

struct Tool {
  std::string mission, output, mode = "paper";
  long long seed = 1, agents = 0;
  bool agents_given = false, quick = false;
  double limit = 0.0;
  CommandLine cli{"tool", "MISSION [options]", "A test tool."};
  Tool() {
    cli.positional("MISSION", &mission, "mission file")
        .text("output,o", &output, "where")
        .text("mode", &mode, "paper | enhanced")
        .integer("seed", &seed, "seed", 0, 100)
        .integer("agents", &agents, "agents", 1, 10, &agents_given)
        .real("time-limit", &limit, "seconds")
        .flag("quick", &quick, "hurry");
  }
  bool parse(std::vector<const char*> args) {
    args.insert(args.begin(), "tool");
    return cli.parse(static_cast<int>(args.size()), args.data());
  }
};

std::string errorOf(std::vector<const char*> args) {
  Tool t;
  try {
    t.parse(args);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

TEST(CommandLine, ParsesEveryKindOfOption) {
  Tool t;
  ASSERT_TRUE(t.parse({"m.yaml", "-o", "p.yaml", "--mode", "enhanced", "--seed", "7", "--agents", "3", "--time-limit",
                       "2.5", "--quick"}));
  EXPECT_EQ(t.mission, "m.yaml");
  EXPECT_EQ(t.output, "p.yaml");
  EXPECT_EQ(t.mode, "enhanced");
  EXPECT_EQ(t.seed, 7);
  EXPECT_EQ(t.agents, 3);
  EXPECT_TRUE(t.agents_given);
  EXPECT_EQ(t.limit, 2.5);
  EXPECT_TRUE(t.quick);
}

TEST(CommandLine, WhatIsNotGivenKeepsItsDefault) {
  Tool t;
  ASSERT_TRUE(t.parse({"m.yaml"}));
  EXPECT_EQ(t.mode, "paper");
  EXPECT_EQ(t.seed, 1);
  EXPECT_FALSE(t.agents_given);
  EXPECT_FALSE(t.quick);
  EXPECT_EQ(t.output, "");
}

TEST(CommandLine, BadValuesAreNamedAsTyped) {
  EXPECT_NE(errorOf({"m.yaml", "--seed", "x"}).find("--seed expects an integer, got 'x'"), std::string::npos);
  EXPECT_NE(errorOf({"m.yaml", "--seed", "3.5"}).find("--seed expects an integer, got '3.5'"), std::string::npos);
  EXPECT_NE(errorOf({"m.yaml", "--time-limit", "soon"}).find("--time-limit expects a number, got 'soon'"),
            std::string::npos);
  EXPECT_NE(errorOf({"m.yaml", "--seed", "101"}).find("--seed = '101': must be in [0, 100]"), std::string::npos);
  EXPECT_NE(errorOf({"m.yaml", "--agents", "0"}).find("--agents = '0': must be in [1, 10]"), std::string::npos);
}

TEST(CommandLine, WhatTheTableDoesNotListIsRefused) {
  EXPECT_NE(errorOf({"m.yaml", "--frobnicate"}).find("--frobnicate"), std::string::npos);
  EXPECT_NE(errorOf({"m.yaml", "--seed"}).find("seed"), std::string::npos);  // its value is missing
  EXPECT_NE(errorOf({"m.yaml", "n.yaml"}).find("one mission file only"), std::string::npos);
  EXPECT_NE(errorOf({}).find("no mission file given"), std::string::npos);
  EXPECT_NE(errorOf({"--frobnicate"}).find("usage: tool MISSION [options]"), std::string::npos);
}

TEST(CommandLine, HelpComesFromTheTable) {
  Tool t;
  testing::internal::CaptureStdout();
  EXPECT_FALSE(t.parse({"--help"}));
  const std::string help = testing::internal::GetCapturedStdout();
  EXPECT_EQ(help, t.cli.help());
  for (const char* listed : {"usage: tool MISSION [options]", "A test tool.", "--output", "-o", "--mode", "--seed",
                             "--agents", "--time-limit", "--quick", "hurry"}) {
    EXPECT_NE(help.find(listed), std::string::npos) << listed;
  }
  Tool u;
  EXPECT_FALSE(u.parse({"m.yaml", "-h"}));
}

}  // namespace
}  // namespace glocal
