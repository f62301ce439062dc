#include "glocal_planner/genetic_planner.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "gene_pool.h"
#include "glocal_core/rng.h"
#include "glocal_planner/enhanced_planner.h"
#include "glocal_planner/evaluator.h"
#include "glocal_planner/mutations.h"
#include "glocal_planner/precedence_repair.h"
#include "glocal_planner/random_chromosomes.h"

namespace glocal_planner {

namespace {
// Comparisons between individuals, some of which may be sketched children: a bound decides every
// comparison it can, and a sketch it cannot is written and timed first, so each outcome is the
// one the exact objectives give. A sketch is also written before it is shared (a parent, an
// elite), so a sketched slot always belongs to exactly one individual.
class Children {
 public:
  Children(const Evaluator& evaluator, Mutator& mutator, GenePool& pool)
      : evaluator_(evaluator), mutator_(mutator), pool_(pool) {}

  // a before b: the smaller objective, ties broken by index (deterministic everywhere).
  bool better(std::vector<Individual>& v, int a, int b) {
    for (;;) {
      // Bitwise, not short-circuit: copies of one plan tie often, so the tie test is a coin flip.
      const double fa = v[a].fitness, fb = v[b].fitness;
      const bool by_value = (fa < fb) | ((fa == fb) & (a < b));
      if (!(v[a].sketched | v[b].sketched)) return by_value;
      // A bound is at most the objective: a sketch not ahead on its bound is not ahead, and an
      // individual ahead of a sketch's bound is ahead of the sketch.
      if (!v[b].sketched) {
        if (!by_value) return false;
        settle(v[a]);
      } else if (!v[a].sketched) {
        if (by_value) return true;
        settle(v[b]);
      } else {
        // Both sketched: write the one with the lower bound, the likelier winner (a winner is
        // written anyway); the other's bound may then decide.
        settle(v[fb < fa ? b : a]);
      }
    }
  }
  // Writes a sketched child's genes and times it: from here on its fitness is its objective.
  // Out of line: rare, and kept out of the selection loops' registers.
  [[gnu::noinline]] void settle(Individual& child) {
    if (!child.sketched) return;
    const int slot = child.slot;
    const int parent = pool_.parent(slot);
    mutator_.build(pool_.sketch(slot), pool_.at(parent), pool_.starts(parent), pool_.at(slot), pool_.starts(slot));
    child.fitness = evaluator_.timeRoutes(pool_.at(slot), pool_.starts(slot), pool_.times(slot));
    child.sketched = false;
    pool_.written(slot);
  }

 private:
  const Evaluator& evaluator_;
  Mutator& mutator_;
  GenePool& pool_;
};

// order[0, elites) = the `elites` best of current by Children::better, best first: the list
// std::partial_sort gives (better is a total order), found by one pass that keeps the best so far
// sorted. Nearly every individual fails the first comparison, so the pass is cheap and predictable.
// Every elite is written: the list starts with current[0, elites), the last generation's elites
// (or the initial population), and a sketch enters it only by a comparison better() decides by
// writing it.
void selectElites(std::vector<int>& order, int elites, std::vector<Individual>& current, Children& children) {
  if (elites <= 0) return;
  int count = 0;
  const int population = static_cast<int>(current.size());
  for (int i = 0; i < population; ++i) {
    if (count == elites && !children.better(current, i, order[count - 1])) continue;
    int c = count < elites ? count++ : elites - 1;  // when full, the last one drops out
    for (; c > 0 && children.better(current, i, order[c - 1]); --c) order[c] = order[c - 1];
    order[c] = i;
  }
}

// The best individual, settled (its genes are the plan).
const Individual& bestOf(std::vector<Individual>& current, Children& children) {
  int best = 0;
  for (int i = 1; i < static_cast<int>(current.size()); ++i) {
    if (children.better(current, i, best)) best = i;
  }
  children.settle(current[best]);
  return current[best];
}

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
  PlanResult result;
  result.routes.assign(problem.agents.size(), {});
  const glocal::RouteScore score = glocal::score(problem, evaluator.table(), result.routes);
  result.makespan_s = score.makespan_s;
  result.objective = result.best_initial_objective = evaluator.objective(Genes{});
  result.wall_time_s = secondsSince(started);
  return result;
}

// One generation's offspring after its elites, next[elites, population): each the winner of a
// tournament, mutated with mutation_probability. With `sketch`, an agent shrink's child is kept
// as a sketch with its bound (gene_pool.h); the random draws are the same either way.
struct Breeder {
  const GaParams& params;
  const Evaluator& evaluator;
  Mutator& mutator;
  PrecedenceRepair& repair;
  GenePool& pool;
  Children& children;
  bool sketch;

  // The winner of one tournament: its first entrant against each rival in turn.
  int tournament(std::vector<Individual>& current, int population, glocal::Rng& draw) const {
    const int rounds = params.tournament_size;
    int winner = static_cast<int>(draw.below(population));
    for (int round = 1; round < rounds; ++round) {
      const int rival = static_cast<int>(draw.below(population));
      if (current[rival].sketched | current[winner].sketched) {
        if (children.better(current, rival, winner)) winner = rival;
        continue;
      }
      // Same rule as Children::better, without a branch: the outcome is a coin flip the
      // predictor cannot learn, so a conditional move is cheaper than a jump.
      const double r = current[rival].fitness, w = current[winner].fitness;
      const int take = -static_cast<int>((r < w) | ((r == w) & (rival < winner)));  // all ones or 0
      winner ^= (winner ^ rival) & take;
    }
    if (current[winner].sketched) children.settle(current[winner]);  // a parent, or shared
    return winner;
  }

  // child = a mutant of `parent`, drawing from `draw` (returned advanced); false when the mutation
  // found no move. Out of line: one child in ten takes this path, and the selection loop keeps
  // its generator in registers only if nothing takes its address.
  [[gnu::noinline]] bool mutant(int parent, Individual& child, glocal::Rng& rng) const {
    const int slot = pool.fresh();
    const bool mutated = mutator.mutate(pool.at(parent), pool.starts(parent), pool.at(slot), pool.starts(slot), rng,
                                        sketch, sketch ? &pool.shrinkTable(parent) : nullptr);
    if (!mutated) {
      pool.release(slot);
      return false;
    }
    child.slot = slot;
    if (mutator.sketched()) {
      child.sketched = true;
      child.fitness = evaluator.shrinkBound(mutator.sketch(), pool.at(parent), pool.starts(parent), pool.times(parent));
      pool.holdSketch(slot, parent, mutator.sketch());
      return true;
    }
    const bool repaired = repair.active() && repair.repair(pool.at(slot), pool.starts(slot));
    const Change& change = repaired ? Change{} : mutator.lastChange();
    if (!change.all) pool.copyTimes(parent, slot);  // the routes it did not touch keep theirs
    child.sketched = false;
    child.fitness = evaluator.retime(pool.at(slot), pool.starts(slot), pool.times(slot), change);
    return true;
  }

  // Not inlined into plan(): on its own the loop keeps its counters in registers.
  [[gnu::noinline]] void breed(std::vector<Individual>& current, std::vector<Individual>& next, int elites,
                               glocal::Rng& rng) const {
    const int population = static_cast<int>(current.size());
    const std::uint64_t mutation = glocal::Rng::threshold53(params.mutation_probability);
    // Selection draws from a copy of the generator that never leaves this function, so the
    // compiler keeps its state in registers; the mutation gets the shared one, synchronised.
    glocal::Rng draw = rng;
    for (int k = elites; k < population; ++k) {
      const int winner = tournament(current, population, draw);
      if (draw.below53(mutation)) {  // draw.chance(mutation_probability)
        rng = draw;
        const bool mutated = mutant(current[winner].slot, next[k], rng);
        draw = rng;
        if (mutated) continue;
      }
      next[k] = current[winner];
      pool.keep(next[k].slot);
    }
    rng = draw;
  }
};
}  // namespace

GeneticPlanner::GeneticPlanner(GaParams params, bool sketch_children)
    : params_(std::move(params)), sketch_children_(sketch_children) {
  validate(params_, "GeneticPlanner");
}

PlanResult GeneticPlanner::plan(const glocal::PlanningProblem& problem) const {
  const auto started = Clock::now();
  requireFeasible(problem);
  const Evaluator evaluator(problem);
  if (params_.mode == "enhanced" && !problem.tasks.empty()) return planEnhanced(problem, params_);
  if (problem.tasks.empty()) return emptyPlan(problem, evaluator, started);
  PlanResult result;

  glocal::Rng rng(params_.seed);
  Mutator mutator(problem);
  PrecedenceRepair repair(problem);
  const int population = params_.population;
  const int elites = std::min(params_.eliteCount(), population);

  GenePool pool(2 * static_cast<std::size_t>(population) + 1, problem.agents.size());
  Children children(evaluator, mutator, pool);
  std::vector<Individual> current(population), next(population);
  RandomChromosomes initial(problem);
  for (auto& individual : current) {
    individual.slot = pool.add(initial.draw(rng));
    const int slot = individual.slot;
    pool.starts(slot) = agentGenePositions(problem, pool.at(slot));
    repair.repair(pool.at(slot), pool.starts(slot));
    individual.fitness = evaluator.timeRoutes(pool.at(slot), pool.starts(slot), pool.times(slot));
  }
  std::vector<int> order(population);
  result.best_initial_objective = bestOf(current, children).fitness;

  // A shrink's bound needs the paper's objective (the largest route time) and no precedence repair.
  const bool sketch = sketch_children_ && evaluator.canBound() && !problem.hasPrecedence();
  const Breeder breeder{params_, evaluator, mutator, repair, pool, children, sketch};
  const bool limited = params_.time_limit_s > 0.0;
  const auto deadline = started + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(params_.time_limit_s));
  int generation = 0;
  for (; generation < params_.generations; ++generation) {
    if (limited && Clock::now() >= deadline) break;
    selectElites(order, elites, current, children);
    pool.beginGeneration();
    for (int e = 0; e < elites; ++e) {
      next[e] = current[order[e]];
      pool.keep(next[e].slot);
    }
    breeder.breed(current, next, elites, rng);
    current.swap(next);
  }
  const Individual& best = bestOf(current, children);
  result.routes = decode(problem, pool.at(best.slot));
  result.objective = best.fitness;
  result.makespan_s = glocal::score(problem, evaluator.table(), result.routes).makespan_s;
  result.generations = generation;
  result.wall_time_s = secondsSince(started);
  return result;
}

}  // namespace glocal_planner
