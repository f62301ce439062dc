#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "glocal_planner/ga_params.h"

using namespace glocal_planner;

TEST(GaParams, CommittedConfigIsThePapersSettings) {
  const GaParams p = loadGaParams(std::string(GLOCAL_CONFIG_DIR) + "/planner.yaml");
  EXPECT_EQ(p.mode, "paper");
  EXPECT_EQ(p.population, 500);
  EXPECT_EQ(p.generations, 5000);
  EXPECT_DOUBLE_EQ(p.mutation_probability, 0.1);
  EXPECT_DOUBLE_EQ(p.elitism, 0.05);
  EXPECT_EQ(p.eliteCount(), 25);
}

TEST(GaParams, BadFilesNameKeyAndValue) {
  const std::string path = ::testing::TempDir() + "glocal_params.yaml";
  auto expectBad = [&](const std::string& text, const std::string& needle) {
    std::ofstream(path) << text;
    try {
      loadGaParams(path);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const std::invalid_argument& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find(path), std::string::npos) << message;
      EXPECT_NE(message.find(needle), std::string::npos) << message;
    }
  };
  const std::string good =
      "mode: paper\npopulation: 500\ngenerations: 5000\nmutation_probability: 0.1\nelitism: 0.05\n"
      "tournament_size: 2\nseed: 1\ntime_limit_s: 0\n";
  std::ofstream(path) << good;
  EXPECT_NO_THROW(loadGaParams(path));
  expectBad(good + "crossover: 0.5\n", "crossover");
  expectBad("mode: paper\npopulation: 500\n", "generations");
  std::string s = good;
  expectBad(s.replace(s.find("0.1"), 3, "1.5"), "mutation_probability = '1.5'");
  s = good;
  expectBad(s.replace(s.find("500"), 3, "many"), "population = 'many'");
  s = good;
  expectBad(s.replace(s.find("paper"), 5, "quantum"), "mode = 'quantum'");
  std::remove(path.c_str());
}

// An overlay (a run's params file) changes only what its planner section names; one without a
// planner section changes nothing; a bad value in it names the overlay.
TEST(GaParams, AnOverlayChangesWhatItsPlannerSectionNames) {
  const std::string base = std::string(GLOCAL_CONFIG_DIR) + "/planner.yaml";
  const std::string overlay = ::testing::TempDir() + "glocal_overlay.yaml";
  std::ofstream(overlay) << "planner:\n  population: 40\n  seed: 7\nenvironment:\n  failures: 2\n";
  const GaParams p = loadGaParams(base, overlay);
  EXPECT_EQ(p.population, 40);
  EXPECT_EQ(p.seed, 7u);
  EXPECT_EQ(p.generations, 5000);  // the base file's
  std::ofstream(overlay) << "environment:\n  failures: 2\n";
  EXPECT_EQ(loadGaParams(base, overlay).population, 500);
  std::ofstream(overlay) << "planner:\n  population: -3\n";
  try {
    loadGaParams(base, overlay);
    ADD_FAILURE() << "a negative population was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(overlay), std::string::npos) << e.what();
  }
  std::remove(overlay.c_str());
}

TEST(GaParams, AgentsThatPredictThePlannerNeedAnUntimedOne) {
  GaParams p;
  glocal::RunConfig run;
  run.approach = glocal::Approach::Adaptive;
  run.replan_strategy = glocal::ReplanStrategy::Lookahead;
  EXPECT_NO_THROW(validateForRun(p, run));
  p.time_limit_s = 0.5;
  try {
    validateForRun(p, run);
    FAIL() << "a time-limited planner was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(
        std::string(e.what()).rfind("planner/time_limit_s = '0.5': must be 0 with agent/replan_strategy lookahead", 0),
        0u)
        << e.what();
  }
  run.replan_strategy = glocal::ReplanStrategy::Latency;  // the agents do not run it
  EXPECT_NO_THROW(validateForRun(p, run));
  run.replan_strategy = glocal::ReplanStrategy::Lookahead;
  run.approach = glocal::Approach::Glocal;  // no strategy at all
  EXPECT_NO_THROW(validateForRun(p, run));
}
