#include "glocal_planner/genetic_planner.h"

#include <algorithm>
#include <chrono>
#include <memory>
#include <numeric>
#include <stdexcept>

#include "glocal_core/rng.h"
#include "glocal_planner/evaluator.h"
#include "glocal_planner/mutations.h"

namespace glocal_planner {

namespace {
// Individuals share their genes until mutated: selection copies a pointer, only a mutation
// copies the array. Memory stays bounded by two populations of chromosomes.
struct Individual {
  std::shared_ptr<const Genes> genes;
  double makespan = 0.0;
};

void requireFeasible(const glocal::PlanningProblem& problem) {
  if (problem.agents.empty()) throw std::invalid_argument("planning problem has no agents");
  for (const auto& t : problem.tasks) {
    bool any = false;
    for (const auto& a : problem.agents) any = any || glocal::canDo(a.capabilities, t.capability);
    if (!any) throw std::invalid_argument("task " + std::to_string(t.mission_index) + " has no capable agent");
  }
}
}  // namespace

GeneticPlanner::GeneticPlanner(GaParams params) : params_(std::move(params)) { validate(params_, "GeneticPlanner"); }

PlanResult GeneticPlanner::plan(const glocal::PlanningProblem& problem) const {
  using Clock = std::chrono::steady_clock;
  const auto started = Clock::now();
  requireFeasible(problem);
  PlanResult result;
  const Evaluator evaluator(problem);
  if (problem.tasks.empty()) {
    result.routes.assign(problem.agents.size(), {});
    result.makespan_s = result.best_initial_makespan_s = evaluator.makespan(Genes{});
    result.wall_time_s = std::chrono::duration<double>(Clock::now() - started).count();
    return result;
  }

  glocal::Rng rng(params_.seed);
  Mutator mutator(problem);
  const int population = params_.population;
  const int elites = std::min(params_.eliteCount(), population);

  std::vector<Individual> current(population), next(population);
  for (auto& individual : current) {
    auto genes = std::make_shared<Genes>(randomChromosome(problem, rng));
    individual.makespan = evaluator.makespan(*genes);
    individual.genes = std::move(genes);
  }
  auto better = [&](int a, int b) {  // ties broken by index: deterministic everywhere
    return current[a].makespan < current[b].makespan || (current[a].makespan == current[b].makespan && a < b);
  };
  std::vector<int> order(population);
  auto best_index = [&]() {
    int best = 0;
    for (int i = 1; i < population; ++i) {
      if (better(i, best)) best = i;
    }
    return best;
  };
  result.best_initial_makespan_s = current[best_index()].makespan;

  const bool limited = params_.time_limit_s > 0.0;
  const auto deadline = started + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(params_.time_limit_s));
  int generation = 0;
  for (; generation < params_.generations; ++generation) {
    if (limited && Clock::now() >= deadline) break;
    std::iota(order.begin(), order.end(), 0);
    std::partial_sort(order.begin(), order.begin() + elites, order.end(), better);
    for (int e = 0; e < elites; ++e) next[e] = current[order[e]];
    for (int k = elites; k < population; ++k) {
      int winner = static_cast<int>(rng.below(population));
      for (int round = 1; round < params_.tournament_size; ++round) {
        const int rival = static_cast<int>(rng.below(population));
        if (better(rival, winner)) winner = rival;
      }
      if (rng.chance(params_.mutation_probability)) {
        auto genes = std::make_shared<Genes>(*current[winner].genes);
        if (mutator.mutate(*genes, rng)) {
          next[k].makespan = evaluator.makespan(*genes);
          next[k].genes = std::move(genes);
          continue;
        }
      }
      next[k] = current[winner];
    }
    current.swap(next);
  }
  const Individual& best = current[best_index()];
  result.routes = decode(problem, *best.genes);
  result.makespan_s = best.makespan;
  result.generations = generation;
  result.wall_time_s = std::chrono::duration<double>(Clock::now() - started).count();
  return result;
}

}  // namespace glocal_planner
