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

namespace {
glocal::Mission research() {
  glocal::InstanceSpec spec;
  spec.name = "research";
  spec.tasks = 30;
  spec.agents = 6;
  spec.capabilities = 3;
  spec.failure_margin = 3;
  spec.seed = 4;
  return glocal::generateInstance(spec);
}
}  // namespace

TEST(Simulator, EveryApproachAndFailureKindFinishesEveryTaskWithinTheRules) {
  const glocal::Mission m = research();
  int partial_victims_kept_working = 0, partial_failures = 0;
  for (const std::string approach : {"glocal", "planner", "agents", "adaptive"}) {
    for (const auto kind : {glocal::FailureKind::Full, glocal::FailureKind::Partial, glocal::FailureKind::Mixed}) {
      for (int failures = 1; failures <= 3; ++failures) {
        glocal::RunConfig c = config(approach, failures);
        c.failure_kind = kind;
        Simulator sim(m, c, ga(), 7);
        sim.run();
        const std::string where = approach + " " + glocal::name(kind) + " " + std::to_string(failures);
        const auto& r = sim.referee().result();
        const auto& book = sim.referee().world();
        EXPECT_TRUE(book.allComplete()) << where;
        EXPECT_TRUE(r.aborted.empty()) << where << ": " << r.aborted;
        EXPECT_EQ(static_cast<int>(r.failures.size()), failures) << where;
        if (approach == "agents") { EXPECT_EQ(r.replans_planner, 0) << "approach agents called the planner"; }
        if (approach == "planner") { EXPECT_EQ(r.replans_planner, failures) << where; }
        for (const auto& f : r.failures) {
          const bool partial = f.kind == glocal_environment::FailureExtent::Partial;
          if (kind == glocal::FailureKind::Full) { EXPECT_FALSE(partial) << where; }
          if (kind == glocal::FailureKind::Partial) { EXPECT_TRUE(partial) << where; }
          bool worked_after = false;
          for (std::size_t t = 0; t < m.tasks.size(); ++t) {
            const auto& done = book.completions()[t];
            if (done->agent != f.agent || done->tick <= f.tick) continue;
            if (!partial) ADD_FAILURE() << where << ": " << m.tasks[t].name << " completed after its agent broke";
            // Lost later by another partial failure of the same agent or not: never done with it.
            if (partial) { EXPECT_NE(m.tasks[t].capability, f.capability) << where << ": done without the lost capability"; }
            worked_after = true;
          }
          partial_failures += partial;
          partial_victims_kept_working += partial && worked_after;
        }
      }
    }
  }
  EXPECT_GT(partial_failures, 20);
  EXPECT_GT(partial_victims_kept_working, partial_failures / 2) << "a partially failed agent keeps working";
}

TEST(Simulator, AgentsAllocateEachTaskToTheNearestCapableAgentAtTickZero) {
  // No failures: the round of tick 0 decides every task, from the start positions (empty
  // allocations, w = 0): the capable agent nearest to it, ties to the smaller name. Worked out
  // here without the protocol's code, then checked against who completed each task.
  const glocal::Mission m = research();
  Simulator sim(m, config("agents", 0), ga(), 7);
  sim.run();
  const auto& book = sim.referee().world();
  ASSERT_TRUE(book.allComplete());
  for (std::size_t t = 0; t < m.tasks.size(); ++t) {
    int best = -1;
    double best_d = 0;
    for (std::size_t a = 0; a < m.agents.size(); ++a) {
      if (!glocal::canDo(m.agents[a].capabilities, m.tasks[t].capability)) continue;
      const double d = std::max(glocal::distance(m.agents[a].position, m.tasks[t].position), 1e-3);
      if (best < 0 || d < best_d || (d == best_d && m.agents[a].name < m.agents[best].name)) {
        best = static_cast<int>(a);
        best_d = d;
      }
    }
    EXPECT_EQ(book.completions()[t]->agent, best) << m.tasks[t].name;
  }
  EXPECT_EQ(sim.referee().result().replans_planner, 0);
  EXPECT_TRUE(sim.referee().result().failures.empty());
}

TEST(Simulator, AdaptiveStrategiesAtTheirExtremesBehaveAsPlannerOnlyOrAsGlocal) {
  const glocal::Mission m = research();
  glocal::RunConfig always_planner = config("adaptive", 3);
  always_planner.replan_strategy = glocal::ReplanStrategy::TaskCount;
  always_planner.strategy_max_tasks = 0;  // every failure leaves at least one task to repair
  glocal::RunConfig always_local = config("adaptive", 3);
  always_local.replan_strategy = glocal::ReplanStrategy::Makespan;
  always_local.strategy_max_degradation = 1e9;
  Simulator p(m, always_planner, ga(), 5), l(m, always_local, ga(), 5), planner(m, config("planner", 3), ga(), 5),
      glocal_run(m, config("glocal", 3), ga(), 5);
  p.run();
  l.run();
  planner.run();
  glocal_run.run();
  EXPECT_EQ(p.referee().result().replans_planner, 3);
  EXPECT_EQ(l.referee().result().replans_agents, 3);
  // Same decisions, same runs (the approach name aside).
  EXPECT_EQ(p.referee().result().makespan_ticks, planner.referee().result().makespan_ticks);
  EXPECT_EQ(l.referee().result().makespan_ticks, glocal_run.referee().result().makespan_ticks);
}

TEST(Simulator, FirstSeededIsReproducibleAndLeavesSomeFailuresToThePlanner) {
  glocal::InstanceSpec spec;
  spec.name = "race";
  spec.tasks = 40;
  spec.agents = 10;
  spec.capabilities = 4;
  spec.failure_margin = 3;
  spec.seed = 6;
  const glocal::Mission m = glocal::generateInstance(spec);
  glocal::RunConfig c = config("glocal", 3);
  c.reply_policy = glocal::ReplyPolicy::FirstSeeded;
  c.seeded_check_s = 0.001;  // the first check finds about 1.5 of 9 replies
  int planner = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    Simulator a(m, c, ga(), seed), b(m, c, ga(), seed);
    a.run();
    b.run();
    EXPECT_EQ(a.resultYaml(0.0), b.resultYaml(0.0)) << "seed " << seed;
    planner += a.referee().result().replans_planner;
  }
  EXPECT_GT(planner, 0) << "with `all` every failure of this mission is repaired locally";
}
