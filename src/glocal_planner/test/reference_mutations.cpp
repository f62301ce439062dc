#include "reference_mutations.h"

#include <algorithm>
#include <vector>

namespace glocal_test {

using glocal_planner::Genes;

namespace {
constexpr int kAttempts = 8;  // as in mutations.cpp

struct Segment {
  int agent;
  std::vector<int> tasks;
};

std::vector<Segment> split(const glocal::PlanningProblem& problem, const Genes& genes) {
  const int n = static_cast<int>(problem.tasks.size());
  std::vector<Segment> segments;
  for (int g : genes) {
    if (g >= n) segments.push_back({g - n, {}});
    else segments.back().tasks.push_back(g);
  }
  return segments;
}

Genes join(const glocal::PlanningProblem& problem, const std::vector<Segment>& segments) {
  Genes genes;
  for (const Segment& s : segments) {
    genes.push_back(static_cast<int>(problem.tasks.size()) + s.agent);
    genes.insert(genes.end(), s.tasks.begin(), s.tasks.end());
  }
  return genes;
}

bool capable(const glocal::PlanningProblem& problem, int agent, int task) {
  return glocal::canDo(problem.agents[agent].capabilities, problem.tasks[task].capability);
}

void insertRandomly(std::vector<int>& tasks, int task, glocal::Rng& rng) {
  const auto at = rng.below(static_cast<std::uint32_t>(tasks.size() + 1));
  tasks.insert(tasks.begin() + at, task);
}
}  // namespace

bool referenceGrow(const glocal::PlanningProblem& problem, Genes& genes, glocal::Rng& rng) {
  std::vector<Segment> segments = split(problem, genes);
  std::vector<int> unused;
  for (int a = 0; a < static_cast<int>(problem.agents.size()); ++a) {
    if (std::none_of(segments.begin(), segments.end(), [&](const Segment& s) { return s.agent == a; })) unused.push_back(a);
  }
  if (unused.empty()) return false;
  const int agent = unused[rng.below(static_cast<std::uint32_t>(unused.size()))];
  const auto at = 1 + rng.below(static_cast<std::uint32_t>(genes.size()));
  std::size_t position = 0, segment = 0, offset = 0;
  for (segment = 0; segment < segments.size(); ++segment) {
    const std::size_t length = 1 + segments[segment].tasks.size();
    if (at <= position + length) {
      offset = at - position - 1;
      break;
    }
    position += length;
  }
  auto& donor = segments[segment].tasks;
  Segment grown{agent, std::vector<int>(donor.begin() + offset, donor.end())};
  donor.resize(offset);
  std::vector<int> displaced;
  for (int t : grown.tasks) {
    if (!capable(problem, agent, t)) displaced.push_back(t);
  }
  grown.tasks.erase(std::remove_if(grown.tasks.begin(), grown.tasks.end(), [&](int t) { return !capable(problem, agent, t); }),
                    grown.tasks.end());
  segments.insert(segments.begin() + segment + 1, grown);
  for (int task : displaced) {
    std::vector<std::size_t> candidates;
    for (std::size_t s = 0; s < segments.size(); ++s) {
      if (segments[s].agent != agent && capable(problem, segments[s].agent, task)) candidates.push_back(s);
    }
    insertRandomly(segments[candidates[rng.below(static_cast<std::uint32_t>(candidates.size()))]].tasks, task, rng);
  }
  genes = join(problem, segments);
  return true;
}

bool referenceShrink(const glocal::PlanningProblem& problem, Genes& genes, glocal::Rng& rng) {
  std::vector<Segment> segments = split(problem, genes);
  if (segments.size() < 2) return false;
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    const std::size_t victim = rng.below(static_cast<std::uint32_t>(segments.size()));
    glocal::CapabilityMask others = 0;
    for (std::size_t s = 0; s < segments.size(); ++s) {
      if (s != victim) others |= problem.agents[segments[s].agent].capabilities;
    }
    const std::vector<int> moved = segments[victim].tasks;
    if (!std::all_of(moved.begin(), moved.end(), [&](int t) { return glocal::canDo(others, problem.tasks[t].capability); })) continue;
    segments.erase(segments.begin() + victim);
    for (int task : moved) {
      std::vector<std::size_t> candidates;
      for (std::size_t s = 0; s < segments.size(); ++s) {
        if (capable(problem, segments[s].agent, task)) candidates.push_back(s);
      }
      insertRandomly(segments[candidates[rng.below(static_cast<std::uint32_t>(candidates.size()))]].tasks, task, rng);
    }
    genes = join(problem, segments);
    return true;
  }
  return false;
}

}  // namespace glocal_test
