#include <gtest/gtest.h>

#include "glocal_core/instance_generator.h"
#include "glocal_core/mission_io.h"
#include "glocal_core/mission_validation.h"

using namespace glocal;

TEST(InstanceGenerator, PaperSetupSurvivesAnyThreeFailures) {
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    InstanceSpec spec;
    spec.tasks = 150;
    spec.seed = seed;
    const Mission m = generateInstance(spec);
    ASSERT_EQ(m.agents.size(), 10u);
    ASSERT_EQ(m.tasks.size(), 150u);
    // Each capability has >= 4 holders, so removing any 3 agents leaves one.
    for (std::size_t c = 0; c < m.capabilities.size(); ++c) {
      int holders = 0;
      for (const auto& a : m.agents) holders += canDo(a.capabilities, static_cast<int>(c));
      EXPECT_GE(holders, 4) << "seed " << seed << " capability " << m.capabilities[c];
    }
    EXPECT_NO_THROW(validateMission(m, "generated"));
  }
}

TEST(InstanceGenerator, SeededAndHeterogeneous) {
  InstanceSpec spec;
  spec.seed = 7;
  const std::string a = missionToYaml(generateInstance(spec));
  EXPECT_EQ(a, missionToYaml(generateInstance(spec)));
  spec.seed = 8;
  EXPECT_NE(a, missionToYaml(generateInstance(spec)));
  const Mission m = generateInstance(spec);
  bool differ = false;
  for (const auto& agent : m.agents) differ = differ || agent.capabilities != m.agents[0].capabilities;
  EXPECT_TRUE(differ);
}

TEST(InstanceGenerator, RejectsImpossibleSpecs) {
  InstanceSpec spec;
  spec.failure_margin = 10;  // cannot survive losing every agent
  EXPECT_THROW(generateInstance(spec), std::invalid_argument);
  spec = InstanceSpec{};
  spec.tasks = 0;
  EXPECT_THROW(generateInstance(spec), std::invalid_argument);
}
