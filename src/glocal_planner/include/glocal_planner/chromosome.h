#pragma once
// The MMT encoding of the paper (section V): one integer array holding task genes and agent
// genes. An agent gene is followed by that agent's tasks in execution order, up to the next agent
// gene; the first gene is always an agent gene, and each agent appears at most once, so the length
// is n + (agents used), between n + 1 and n + m. The paper's second array, the task parameters
// (capability, duration, location), never changes during the search, so it is kept once per
// problem (PlanningProblem + TravelTable) instead of once per individual.
#include <vector>

#include "glocal_core/planning_problem.h"
#include "glocal_core/routes.h"

namespace glocal_planner {

using Genes = std::vector<int>;

class GeneCodec {
 public:
  explicit GeneCodec(int task_count) : task_count_(task_count) {}
  bool isAgent(int gene) const { return gene >= task_count_; }
  int agentOf(int gene) const { return gene - task_count_; }
  int geneOf(int agent) const { return task_count_ + agent; }
  int taskCount() const { return task_count_; }

 private:
  int task_count_;
};

// Positions of a chromosome's agent genes, in order: segment s (the agent of genes[starts[s]])
// runs from there to starts[s + 1] or the end. The GA keeps them with each chromosome, and the
// mutations keep them up to date, so neither mutations nor evaluation scan the genes for them.
using Starts = std::vector<int>;
Starts agentGenePositions(const glocal::PlanningProblem& problem, const Genes& genes);
// One past the last gene of segment s.
inline int segmentEnd(const Genes& genes, const Starts& starts, std::size_t s) {
  return s + 1 < starts.size() ? starts[s + 1] : static_cast<int>(genes.size());
}

// Which routes a mutation changed, so the evaluator can re-time only those.
struct Change {
  bool all = true;           // agent set or many routes changed (grow, shrink): re-time everything
  int segments[2] = {-1, -1};  // otherwise the one or two segments whose routes changed (same
                               // index before and after the change; the agent is its first gene)
  int count = 0;
};

// Routes (one per planning agent) from genes, and back; encode lists only agents with tasks.
std::vector<glocal::Route> decode(const glocal::PlanningProblem& problem, const Genes& genes);
Genes encode(const glocal::PlanningProblem& problem, const std::vector<glocal::Route>& routes);

// True when genes are a valid chromosome: starts with an agent gene, every agent at most once,
// every task exactly once, and each task after an agent that has its capability.
bool isFeasible(const glocal::PlanningProblem& problem, const Genes& genes);

}  // namespace glocal_planner
