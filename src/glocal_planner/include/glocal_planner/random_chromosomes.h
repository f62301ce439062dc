#pragma once
// Random feasible chromosomes, the GA's initial population: every task to a uniformly chosen
// capable agent, in random order, agent genes in random order. The capable agents of each
// capability are listed once, and the scratch is reused, so drawing a population allocates only
// the chromosomes; the draws are those of randomChromosome(), which is one RandomChromosomes draw.
#include <vector>

#include "glocal_core/planning_problem.h"
#include "glocal_core/rng.h"
#include "glocal_planner/chromosome.h"

namespace glocal_planner {

class RandomChromosomes {
 public:
  explicit RandomChromosomes(const glocal::PlanningProblem& problem);
  Genes draw(glocal::Rng& rng);

 private:
  const glocal::PlanningProblem& problem_;
  GeneCodec codec_;
  std::vector<std::vector<int>> capable_;  // per capability: the agents that have it, in order
  std::vector<int> order_, owner_, first_, agents_, routes_;
};

// A random feasible chromosome (see RandomChromosomes).
Genes randomChromosome(const glocal::PlanningProblem& problem, glocal::Rng& rng);

}  // namespace glocal_planner
