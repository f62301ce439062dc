// The in-process simulator on small generated missions: it ends by itself with every task done,
// under both approaches and any failure count, and the same seed gives the same result.
#include <gtest/gtest.h>

#include "glocal_core/instance_generator.h"
#include "glocal_sim/simulator.h"

using namespace glocal_sim;

namespace {
glocal::RunConfig config(const std::string& approach, int failures) {
  glocal::RunConfig c;
  c.approach = glocal::parseApproach("approach", approach);
  c.failures = failures;
  return c;  // the committed defaults' values (tick_s 1, deterministic, replan_ticks 5, ...)
}

glocal_planner::GaParams ga() {
  glocal_planner::GaParams g;
  g.population = 40;
  g.generations = 200;
  return g;
}
}  // namespace

TEST(Simulator, EveryTaskDoneAndEveryFailureRepairedUnderBothApproaches) {
  glocal::InstanceSpec spec;
  spec.name = "sim";
  spec.tasks = 30;
  spec.agents = 6;
  spec.capabilities = 3;
  spec.failure_margin = 3;
  spec.seed = 4;
  const glocal::Mission m = glocal::generateInstance(spec);
  for (const std::string approach : {"glocal", "planner"}) {
    for (int failures = 0; failures <= 3; ++failures) {
      Simulator sim(m, config(approach, failures), ga(), 7);
      sim.run();
      const auto& r = sim.referee().result();
      EXPECT_TRUE(sim.referee().world().allComplete()) << approach << " " << failures;
      EXPECT_EQ(static_cast<int>(r.failures.size()), failures) << approach;
      EXPECT_EQ(r.replans_agents + r.replans_planner, failures);
      if (approach == "planner") EXPECT_EQ(r.replans_planner, failures);
      else EXPECT_EQ(r.replans_agents, failures);  // every reply awaited, w_i = 0: always local
      for (const auto& f : r.failures) {
        for (std::size_t t = 0; t < m.tasks.size(); ++t) {
          const auto& c = sim.referee().world().completions()[t];
          if (c->agent == f.agent) {
            EXPECT_LE(c->tick, f.tick) << "completed after its agent broke";
          }
        }
      }
    }
  }
}

TEST(Simulator, SameSeedSameResultOtherSeedOtherFailures) {
  glocal::InstanceSpec spec;
  spec.name = "sim";
  spec.tasks = 25;
  spec.agents = 5;
  spec.capabilities = 2;
  spec.failure_margin = 2;
  spec.seed = 9;
  const glocal::Mission m = glocal::generateInstance(spec);
  Simulator a(m, config("planner", 2), ga(), 3), b(m, config("planner", 2), ga(), 3), c(m, config("planner", 2), ga(), 4);
  a.run();
  b.run();
  c.run();
  EXPECT_EQ(a.resultYaml(0.0), b.resultYaml(0.0));
  EXPECT_NE(a.resultYaml(0.0), c.resultYaml(0.0));
}
