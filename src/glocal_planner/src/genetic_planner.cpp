#include "glocal_planner/genetic_planner.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "glocal_core/rng.h"
#include "glocal_planner/enhanced_planner.h"
#include "glocal_planner/evaluator.h"
#include "glocal_planner/mutations.h"
#include "glocal_planner/precedence_repair.h"

namespace glocal_planner {

namespace {
// Chromosomes live in a pool and individuals share them until mutated: selection copies a slot
// number, only a mutation writes genes (into a recycled slot, reusing its memory). At most two
// populations of chromosomes are alive, so memory is bounded by 2 x population x chromosome.
// Each slot also keeps its agent gene positions and route times (one per agent), so a mutation
// neither scans for agent genes nor re-times routes it did not touch.
class GenePool {
 public:
  GenePool(std::size_t capacity, std::size_t agents) : agents_(agents) {
    genes_.reserve(capacity);
    starts_.reserve(capacity);
    times_.reserve(capacity);
  }
  int add(Genes genes) {
    const int slot = freshSlot();
    genes_[slot] = std::move(genes);
    return slot;  // starts and times: the caller fills them
  }
  // A slot for a new chromosome (its old contents are overwritten; the vectors keep their capacity).
  int fresh() { return freshSlot(); }
  void copyTimes(int from, int to) { times_[to] = times_[from]; }
  void ref(int slot) { ++refs_[slot]; }
  void unref(int slot) {
    if (--refs_[slot] == 0) free_.push_back(slot);
  }
  Genes& at(int slot) { return genes_[slot]; }
  Starts& starts(int slot) { return starts_[slot]; }
  double* times(int slot) { return times_[slot].data(); }

 private:
  int freshSlot() {
    int slot;
    if (free_.empty()) {
      slot = static_cast<int>(genes_.size());
      genes_.emplace_back();
      starts_.emplace_back();
      times_.emplace_back(agents_, 0.0);
      refs_.push_back(0);
    } else {
      slot = free_.back();
      free_.pop_back();
    }
    refs_[slot] = 1;
    return slot;
  }
  std::size_t agents_;
  std::vector<Genes> genes_;
  std::vector<Starts> starts_;
  std::vector<std::vector<double>> times_;
  std::vector<int> refs_;
  std::vector<int> free_;
};

// order[0, elites) = the `elites` best of [0, population) by `better`, best first: the list
// std::partial_sort gives (`better` is a total order), found by one pass that keeps the best so far
// sorted. Nearly every individual fails the first comparison, so the pass is cheap and predictable.
template <typename Better>
void selectElites(std::vector<int>& order, int elites, int population, Better better) {
  if (elites <= 0) return;
  int count = 0;
  for (int i = 0; i < population; ++i) {
    if (count == elites && !better(i, order[count - 1])) continue;
    int c = count < elites ? count++ : elites - 1;  // when full, the last one drops out
    for (; c > 0 && better(i, order[c - 1]); --c) order[c] = order[c - 1];
    order[c] = i;
  }
}

struct Individual {
  int slot = -1;
  double fitness = 0.0;  // the objective: lower is better
};

void requireFeasible(const glocal::PlanningProblem& problem) {
  if (problem.agents.empty()) throw std::invalid_argument("planning problem has no agents");
  for (const auto& t : problem.tasks) {
    bool any = false;
    for (const auto& a : problem.agents) any = any || glocal::canDo(a.capabilities, t.capability);
    if (!any) throw std::invalid_argument("task " + std::to_string(t.mission_index) + " has no capable agent");
  }
}

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point started) { return std::chrono::duration<double>(Clock::now() - started).count(); }

// Nothing to plan: every agent stays where it is.
PlanResult emptyPlan(const glocal::PlanningProblem& problem, const Evaluator& evaluator, Clock::time_point started) {
  const glocal::TravelTable table(problem);
  PlanResult result;
  result.routes.assign(problem.agents.size(), {});
  const glocal::RouteScore score = glocal::score(problem, table, result.routes);
  result.makespan_s = score.makespan_s;
  result.objective = result.best_initial_objective = evaluator.objective(Genes{});
  result.wall_time_s = secondsSince(started);
  return result;
}

// One generation's offspring after its elites, next[elites, population): each the winner of a
// tournament, mutated with mutation_probability.
struct Breeder {
  const GaParams& params;
  const Evaluator& evaluator;
  Mutator& mutator;
  PrecedenceRepair& repair;
  GenePool& pool;

  void breed(const std::vector<Individual>& current, std::vector<Individual>& next, int elites,
             glocal::Rng& rng) const {
    const int population = static_cast<int>(current.size());
    const int tournament = params.tournament_size;
    const double mutation = params.mutation_probability;
    // Selection draws from a copy of the generator that never leaves this function, so the
    // compiler keeps its state in registers; the mutation gets the shared one, synchronised.
    glocal::Rng draw = rng;
    for (int k = elites; k < population; ++k) {
      int winner = static_cast<int>(draw.below(population));
      for (int round = 1; round < tournament; ++round) {
        const int rival = static_cast<int>(draw.below(population));
        // Same rule as better(), without a branch: the outcome is a coin flip the predictor
        // cannot learn, so a conditional move is cheaper than a jump.
        const double r = current[rival].fitness, w = current[winner].fitness;
        const int take = -static_cast<int>((r < w) | ((r == w) & (rival < winner)));  // all ones or 0
        winner ^= (winner ^ rival) & take;
      }
      if (draw.chance(mutation)) {
        const int slot = pool.fresh();
        const int parent = current[winner].slot;
        rng = draw;
        const bool mutated =
            mutator.mutate(pool.at(parent), pool.starts(parent), pool.at(slot), pool.starts(slot), rng);
        draw = rng;
        if (mutated) {
          const Change& change = repair.repair(pool.at(slot), pool.starts(slot)) ? Change{} : mutator.lastChange();
          if (!change.all) pool.copyTimes(parent, slot);  // the routes it did not touch keep theirs
          next[k].fitness = evaluator.retime(pool.at(slot), pool.starts(slot), pool.times(slot), change);
          next[k].slot = slot;
          continue;
        }
        pool.unref(slot);
      }
      next[k] = current[winner];
      pool.ref(next[k].slot);
    }
    rng = draw;
  }
};
}  // namespace

GeneticPlanner::GeneticPlanner(GaParams params) : params_(std::move(params)) { validate(params_, "GeneticPlanner"); }

PlanResult GeneticPlanner::plan(const glocal::PlanningProblem& problem) const {
  const auto started = Clock::now();
  requireFeasible(problem);
  const Evaluator evaluator(problem);
  if (params_.mode == "enhanced" && !problem.tasks.empty()) return planEnhanced(problem, params_);
  if (problem.tasks.empty()) return emptyPlan(problem, evaluator, started);
  const glocal::TravelTable table(problem);
  PlanResult result;

  glocal::Rng rng(params_.seed);
  Mutator mutator(problem);
  PrecedenceRepair repair(problem);
  const int population = params_.population;
  const int elites = std::min(params_.eliteCount(), population);

  GenePool pool(2 * static_cast<std::size_t>(population) + 1, problem.agents.size());
  std::vector<Individual> current(population), next(population);
  for (auto& individual : current) {
    individual.slot = pool.add(randomChromosome(problem, rng));
    const int slot = individual.slot;
    pool.starts(slot) = agentGenePositions(problem, pool.at(slot));
    repair.repair(pool.at(slot), pool.starts(slot));
    individual.fitness = evaluator.timeRoutes(pool.at(slot), pool.starts(slot), pool.times(slot));
  }
  auto better = [&](int a, int b) {  // ties broken by index: deterministic everywhere
    return current[a].fitness < current[b].fitness || (current[a].fitness == current[b].fitness && a < b);
  };
  std::vector<int> order(population);
  auto best_index = [&]() {
    int best = 0;
    for (int i = 1; i < population; ++i) {
      if (better(i, best)) best = i;
    }
    return best;
  };
  result.best_initial_objective = current[best_index()].fitness;

  const Breeder breeder{params_, evaluator, mutator, repair, pool};
  const bool limited = params_.time_limit_s > 0.0;
  const auto deadline = started + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(params_.time_limit_s));
  int generation = 0;
  for (; generation < params_.generations; ++generation) {
    if (limited && Clock::now() >= deadline) break;
    selectElites(order, elites, population, better);
    for (int e = 0; e < elites; ++e) {
      next[e] = current[order[e]];
      pool.ref(next[e].slot);
    }
    breeder.breed(current, next, elites, rng);
    for (const Individual& individual : current) pool.unref(individual.slot);
    current.swap(next);
  }
  const Individual& best = current[best_index()];
  result.routes = decode(problem, pool.at(best.slot));
  result.objective = best.fitness;
  result.makespan_s = glocal::score(problem, table, result.routes).makespan_s;
  result.generations = generation;
  result.wall_time_s = secondsSince(started);
  return result;
}

}  // namespace glocal_planner
