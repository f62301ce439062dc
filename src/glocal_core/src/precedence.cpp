#include "glocal_core/precedence.h"

#include <algorithm>
#include <functional>
#include <queue>

#include "glocal_core/mission_error.h"

namespace glocal {

namespace {

// Union-find over the pairs: each task's group root (the group's smallest task). Counts each
// task's predecessors into `indegree`.
std::vector<int> groupRoots(const PlanningProblem& problem, const std::string& source, std::vector<int>& indegree) {
  const int n = static_cast<int>(problem.tasks.size());
  std::vector<int> parent(n);
  for (int t = 0; t < n; ++t) parent[t] = t;
  std::function<int(int)> root = [&](int t) { return parent[t] == t ? t : parent[t] = root(parent[t]); };
  indegree.assign(n, 0);
  for (int t = 0; t < n; ++t) {
    for (int s : problem.tasks[t].before) {
      if (s < 0 || s >= n || s == t) {
        throw MissionError(source, "tasks[" + std::to_string(t) + "].before", std::to_string(s),
                           "not another task of the problem");
      }
      ++indegree[s];
      const int a = root(t), b = root(s);
      parent[std::max(a, b)] = std::min(a, b);
    }
  }
  std::vector<int> roots(n);
  for (int t = 0; t < n; ++t) roots[t] = root(t);
  return roots;
}

// Groups numbered in the order of their smallest task, with what they need and their pin.
void numberGroups(const PlanningProblem& problem, const std::string& source, const std::vector<int>& roots,
                  PrecedenceGroups& g) {
  const int n = static_cast<int>(problem.tasks.size());
  std::vector<int> number(n, -1);
  g.group_of.resize(n);
  for (int t = 0; t < n; ++t) {
    const int r = roots[t];
    if (number[r] < 0) {
      number[r] = static_cast<int>(g.members.size());
      g.members.emplace_back();
      g.needs.push_back(0);
      g.pinned.push_back(-1);
    }
    const int k = number[r];
    g.group_of[t] = k;
    g.needs[k] |= CapabilityMask{1} << problem.tasks[t].capability;
    const int pin = problem.tasks[t].pinned_agent;
    if (pin >= 0) {
      if (g.pinned[k] >= 0 && g.pinned[k] != pin) {
        throw MissionError(source, "tasks[" + std::to_string(t) + "].pinned_agent", std::to_string(pin),
                           "its precedence group is already bound to another agent's task in progress");
      }
      g.pinned[k] = pin;
    }
  }
}

// Kahn's algorithm per group, smallest ready index first; a task left over is on a cycle.
void orderMembers(const PlanningProblem& problem, const std::string& source, std::vector<int> indegree,
                  PrecedenceGroups& g) {
  const int n = static_cast<int>(problem.tasks.size());
  std::priority_queue<int, std::vector<int>, std::greater<int>> ready;
  for (int t = 0; t < n; ++t) {
    if (indegree[t] == 0) ready.push(t);
  }
  int placed = 0;
  while (!ready.empty()) {
    const int t = ready.top();
    ready.pop();
    g.members[g.group_of[t]].push_back(t);
    ++placed;
    for (int s : problem.tasks[t].before) {
      if (--indegree[s] == 0) ready.push(s);
    }
  }
  if (placed == n) return;
  for (int t = 0; t < n; ++t) {
    if (indegree[t] > 0) {
      throw MissionError(source, "tasks[" + std::to_string(t) + "].before", std::to_string(t),
                         "is on a precedence cycle");
    }
  }
}

// Direct links both ways, and transitive successors: a depth-first walk per task (groups are small).
void linkTasks(const PlanningProblem& problem, PrecedenceGroups& g) {
  const int n = static_cast<int>(problem.tasks.size());
  g.ancestors.assign(n, {});
  g.descendants.assign(n, {});
  g.linked.assign(n, {});
  for (int t = 0; t < n; ++t) {
    for (int s : problem.tasks[t].before) {
      g.linked[t].push_back(s);
      g.linked[s].push_back(t);
    }
  }
  std::vector<int> seen(n, -1), stack;
  for (int t = 0; t < n; ++t) {
    stack.assign(problem.tasks[t].before.begin(), problem.tasks[t].before.end());
    while (!stack.empty()) {
      const int s = stack.back();
      stack.pop_back();
      if (seen[s] == t) continue;
      seen[s] = t;
      g.descendants[t].push_back(s);
      g.ancestors[s].push_back(t);
      stack.insert(stack.end(), problem.tasks[s].before.begin(), problem.tasks[s].before.end());
    }
  }
}

}  // namespace

PrecedenceGroups precedenceGroups(const PlanningProblem& problem, const std::string& source) {
  PrecedenceGroups g;
  std::vector<int> indegree;
  const std::vector<int> roots = groupRoots(problem, source, indegree);
  numberGroups(problem, source, roots, g);
  orderMembers(problem, source, indegree, g);
  linkTasks(problem, g);
  return g;
}

std::vector<std::pair<int, int>> brokenPrecedence(const PlanningProblem& problem, const std::vector<Route>& routes) {
  std::vector<std::pair<int, int>> where(problem.tasks.size(), {-1, -1});  // (agent, position)
  for (std::size_t a = 0; a < routes.size(); ++a) {
    for (std::size_t i = 0; i < routes[a].size(); ++i) where.at(routes[a][i]) = {static_cast<int>(a), static_cast<int>(i)};
  }
  std::vector<std::pair<int, int>> broken;
  for (std::size_t t = 0; t < problem.tasks.size(); ++t) {
    const int pin = problem.tasks[t].pinned_agent;
    if (pin >= 0 && where[t].first != pin) broken.emplace_back(static_cast<int>(t), -1);
    for (int s : problem.tasks[t].before) {
      const auto& a = where[t];
      const auto& b = where[s];
      if (a.first < 0 || a.first != b.first || a.second >= b.second) broken.emplace_back(static_cast<int>(t), s);
    }
  }
  return broken;
}

PrecedenceGroups missionGroups(const Mission& mission) { return precedenceGroups(initialProblem(mission), "(mission)"); }

std::vector<int> pendingUnit(const PrecedenceGroups& groups, int task, const std::vector<bool>& completed) {
  const auto& members = groups.members.at(groups.group_of.at(task));
  if (members.size() == 1) return completed.at(task) ? std::vector<int>{} : std::vector<int>{task};
  // Walk the pairs from `task` through uncompleted tasks only (the group is small).
  std::vector<int> reached, stack{task};
  while (!stack.empty()) {
    const int t = stack.back();
    stack.pop_back();
    if (std::find(reached.begin(), reached.end(), t) != reached.end()) continue;
    reached.push_back(t);
    for (int u : groups.linked[t]) {
      if (!completed.at(u)) stack.push_back(u);  // a completed task links nothing
    }
  }
  std::vector<int> unit;
  for (int t : members) {
    if (!completed.at(t) && std::find(reached.begin(), reached.end(), t) != reached.end()) unit.push_back(t);
  }
  return unit;
}

std::vector<int> unitHeads(const PrecedenceGroups& groups, const std::vector<int>& tasks, const std::vector<bool>& completed) {
  std::vector<int> heads;
  for (int task : tasks) {
    const std::vector<int> unit = pendingUnit(groups, task, completed);
    if (unit.empty()) continue;
    if (std::find(heads.begin(), heads.end(), unit.front()) == heads.end()) heads.push_back(unit.front());
  }
  return heads;
}

CapabilityMask unitNeeds(const Mission& mission, const std::vector<int>& unit) {
  CapabilityMask needs = 0;
  for (int t : unit) needs |= CapabilityMask{1} << mission.tasks[t].capability;
  return needs;
}

}  // namespace glocal
