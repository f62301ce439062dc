#include "glocal_planner/chromosome.h"

namespace glocal_planner {

std::vector<glocal::Route> decode(const glocal::PlanningProblem& problem, const Genes& genes) {
  const GeneCodec codec(static_cast<int>(problem.tasks.size()));
  std::vector<glocal::Route> routes(problem.agents.size());
  glocal::Route* current = nullptr;
  for (int g : genes) {
    if (codec.isAgent(g)) current = &routes.at(codec.agentOf(g));
    else if (current) current->push_back(g);
  }
  return routes;
}

Genes encode(const glocal::PlanningProblem& problem, const std::vector<glocal::Route>& routes) {
  const GeneCodec codec(static_cast<int>(problem.tasks.size()));
  Genes genes;
  for (std::size_t a = 0; a < routes.size(); ++a) {
    if (routes[a].empty()) continue;
    genes.push_back(codec.geneOf(static_cast<int>(a)));
    genes.insert(genes.end(), routes[a].begin(), routes[a].end());
  }
  return genes;
}

Starts agentGenePositions(const glocal::PlanningProblem& problem, const Genes& genes) {
  const GeneCodec codec(static_cast<int>(problem.tasks.size()));
  Starts starts;
  starts.reserve(problem.agents.size());
  for (std::size_t i = 0; i < genes.size(); ++i) {
    if (codec.isAgent(genes[i])) starts.push_back(static_cast<int>(i));
  }
  return starts;
}

bool isFeasible(const glocal::PlanningProblem& problem, const Genes& genes) {
  const int n = static_cast<int>(problem.tasks.size());
  const int m = static_cast<int>(problem.agents.size());
  const GeneCodec codec(n);
  if (genes.empty() || !codec.isAgent(genes[0])) return false;
  std::vector<int> task_seen(n, 0), agent_seen(m, 0);
  int owner = -1;
  for (int g : genes) {
    if (g < 0 || g >= n + m) return false;
    if (codec.isAgent(g)) {
      owner = codec.agentOf(g);
      if (agent_seen[owner]++) return false;
    } else {
      if (task_seen[g]++) return false;
      if (!glocal::canDo(problem.agents[owner].capabilities, problem.tasks[g].capability)) return false;
    }
  }
  for (int seen : task_seen) {
    if (seen != 1) return false;
  }
  return true;
}

}  // namespace glocal_planner
