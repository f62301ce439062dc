#include "glocal_planner/random_chromosomes.h"

#include <algorithm>
#include <numeric>

namespace glocal_planner {

RandomChromosomes::RandomChromosomes(const glocal::PlanningProblem& problem)
    : problem_(problem), codec_(static_cast<int>(problem.tasks.size())) {
  int capabilities = 0;
  for (const auto& t : problem.tasks) capabilities = std::max(capabilities, t.capability + 1);
  capable_.resize(static_cast<std::size_t>(capabilities));
  for (int c = 0; c < capabilities; ++c) {
    for (std::size_t a = 0; a < problem.agents.size(); ++a) {
      if (glocal::canDo(problem.agents[a].capabilities, c)) capable_[c].push_back(static_cast<int>(a));
    }
  }
}

Genes RandomChromosomes::draw(glocal::Rng& rng) {
  const int n = static_cast<int>(problem_.tasks.size());
  const int m = static_cast<int>(problem_.agents.size());
  order_.resize(n);
  std::iota(order_.begin(), order_.end(), 0);
  for (int i = n - 1; i > 0; --i) std::swap(order_[i], order_[rng.below(static_cast<std::uint32_t>(i + 1))]);
  // Each task, in that order, to a capable agent; then each agent's tasks in the order drawn
  // (a counting sort by owner, stable).
  owner_.resize(n);
  first_.assign(static_cast<std::size_t>(m) + 1, 0);
  for (int k = 0; k < n; ++k) {
    const auto& capable = capable_[problem_.tasks[order_[k]].capability];
    owner_[k] = capable[rng.below(static_cast<std::uint32_t>(capable.size()))];
    ++first_[owner_[k] + 1];
  }
  std::partial_sum(first_.begin(), first_.end(), first_.begin());
  routes_.resize(n);
  agents_.assign(first_.begin(), first_.end() - 1);  // next free place per agent, borrowed
  for (int k = 0; k < n; ++k) routes_[agents_[owner_[k]]++] = order_[k];
  // Agent genes in random order (their order has no cost, but keeps the population diverse).
  agents_.resize(m);
  std::iota(agents_.begin(), agents_.end(), 0);
  for (int i = m - 1; i > 0; --i) std::swap(agents_[i], agents_[rng.below(static_cast<std::uint32_t>(i + 1))]);
  Genes genes;
  genes.reserve(static_cast<std::size_t>(n + m));
  for (int a : agents_) {
    if (first_[a] == first_[a + 1]) continue;
    genes.push_back(codec_.geneOf(a));
    genes.insert(genes.end(), routes_.begin() + first_[a], routes_.begin() + first_[a + 1]);
  }
  if (genes.empty()) genes.push_back(codec_.geneOf(agents_[0]));  // no tasks: one idle agent
  return genes;
}

Genes randomChromosome(const glocal::PlanningProblem& problem, glocal::Rng& rng) {
  return RandomChromosomes(problem).draw(rng);
}

}  // namespace glocal_planner
