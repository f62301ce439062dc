#include "glocal_planner/precedence_repair.h"

#include <algorithm>

namespace glocal_planner {

PrecedenceRepair::PrecedenceRepair(const glocal::PlanningProblem& problem)
    : problem_(problem),
      groups_(glocal::precedenceGroups(problem, "(planning problem)")),
      codec_(static_cast<int>(problem.tasks.size())),
      owner_(problem.tasks.size(), -1),
      position_(problem.tasks.size(), -1) {
  for (std::size_t g = 0; g < groups_.size(); ++g) {
    if (groups_.members[g].size() > 1 || groups_.pinned[g] >= 0) linked_.push_back(static_cast<int>(g));
  }
}

bool PrecedenceRepair::broken(int group) const {
  const auto& members = groups_.members[group];
  const int agent = owner_[members.front()];
  if (groups_.pinned[group] >= 0 && agent != groups_.pinned[group]) return true;
  for (int t : members) {
    if (owner_[t] != agent) return true;
    for (int s : problem_.tasks[t].before) {
      if (position_[s] <= position_[t]) return true;
    }
  }
  return false;
}

int PrecedenceRepair::targetAgent(int group, const std::vector<glocal::Route>& routes) const {
  if (groups_.pinned[group] >= 0) return groups_.pinned[group];
  const auto& members = groups_.members[group];
  for (auto it = members.rbegin(); it != members.rend(); ++it) {
    const int a = owner_[*it];
    if (groups_.canTake(problem_, a, group)) return a;
  }
  for (std::size_t a = 0; a < routes.size(); ++a) {
    if (groups_.canTake(problem_, static_cast<int>(a), group)) return static_cast<int>(a);
  }
  return owner_[members.back()];  // unreachable for a validated problem: leave the agent as it is
}

void PrecedenceRepair::reorder(int group, glocal::Route& route) const {
  std::vector<int> slots, members;
  for (std::size_t i = 0; i < route.size(); ++i) {
    if (groups_.group_of[route[i]] == group) {
      slots.push_back(static_cast<int>(i));
      members.push_back(route[i]);  // in their current order
    }
  }
  // Stable topological order: each slot takes the earliest-standing member all of whose
  // predecessors are placed.
  std::vector<char> placed(members.size(), 0);
  std::vector<int> order;
  for (std::size_t k = 0; k < members.size(); ++k) {
    for (std::size_t i = 0; i < members.size(); ++i) {
      if (placed[i]) continue;
      bool ready = true;
      for (int a : groups_.ancestors[members[i]]) {
        for (std::size_t j = 0; j < members.size() && ready; ++j) ready = !(members[j] == a && !placed[j]);
      }
      if (!ready) continue;
      placed[i] = 1;
      order.push_back(members[i]);
      break;
    }
  }
  for (std::size_t k = 0; k < slots.size(); ++k) route[slots[k]] = order[k];
}

bool PrecedenceRepair::repair(Genes& genes, Starts& starts) {
  if (linked_.empty()) return false;
  int agent = -1;
  for (std::size_t i = 0; i < genes.size(); ++i) {
    if (codec_.isAgent(genes[i])) {
      agent = codec_.agentOf(genes[i]);
    } else {
      owner_[genes[i]] = agent;
      position_[genes[i]] = static_cast<int>(i);
    }
  }
  std::vector<int> broken_groups;
  for (int g : linked_) {
    if (broken(g)) broken_groups.push_back(g);
  }
  if (broken_groups.empty()) return false;

  std::vector<glocal::Route> routes = decode(problem_, genes);
  std::vector<int> agent_order;  // the agents' gene order, kept
  for (int s : starts) agent_order.push_back(codec_.agentOf(genes[s]));
  for (int g : broken_groups) {
    const int target = targetAgent(g, routes);
    std::vector<int> moving;
    for (int t : groups_.members[g]) {
      if (owner_[t] == target) continue;
      auto& from = routes[owner_[t]];
      from.erase(std::find(from.begin(), from.end(), t));
      moving.push_back(t);  // in topological order
      owner_[t] = target;
    }
    glocal::Route& route = routes[target];
    if (!moving.empty()) {
      auto at = std::find_if(route.begin(), route.end(), [&](int t) { return groups_.group_of[t] == g; });
      route.insert(at, moving.begin(), moving.end());
      if (std::find(agent_order.begin(), agent_order.end(), target) == agent_order.end()) agent_order.push_back(target);
    }
    reorder(g, route);
  }
  genes.clear();
  for (int a : agent_order) {
    genes.push_back(codec_.geneOf(a));
    genes.insert(genes.end(), routes[a].begin(), routes[a].end());
  }
  starts = agentGenePositions(problem_, genes);
  return true;
}

}  // namespace glocal_planner
