#pragma once
// The paper's four mutations (section V), each keeping the chromosome feasible (every task only
// after an agent with its capability). Each returns false, leaving the genes unchanged, when it
// finds no legal move within a few random tries.
#include <vector>

#include "glocal_core/planning_problem.h"
#include "glocal_core/rng.h"
#include "glocal_planner/chromosome.h"

namespace glocal_planner {

class Mutator {
 public:
  explicit Mutator(const glocal::PlanningProblem& problem);

  // Swap two task genes (within one agent or between two).
  bool taskSwap(Genes& genes, glocal::Rng& rng) const;
  // Move one task gene to another place (within one agent or to another).
  bool taskInsert(Genes& genes, glocal::Rng& rng) const;
  // Add an unused agent gene at a random place; it takes the tasks up to the next agent gene, and
  // those it cannot do are randomly re-allocated to capable agents.
  bool agentGrow(Genes& genes, glocal::Rng& rng);
  // Remove an agent gene; its tasks are randomly re-allocated to capable remaining agents.
  bool agentShrink(Genes& genes, glocal::Rng& rng);
  // One of the four, chosen uniformly; falls through to the others if the pick finds no move.
  bool mutate(Genes& genes, glocal::Rng& rng);

 private:
  int ownerAt(const Genes& genes, std::size_t position) const;
  bool capable(int agent, int task) const {
    return glocal::canDo(agent_capabilities_[agent], task_capability_[task]);
  }
  void toSegments(const Genes& genes);
  void fromSegments(Genes& genes) const;
  void insertRandomly(std::size_t segment, int task, glocal::Rng& rng);

  GeneCodec codec_;
  std::vector<glocal::CapabilityMask> agent_capabilities_;
  std::vector<int> task_capability_;
  // Scratch space reused between calls (no allocation in the steady state).
  struct Segment {
    int agent;
    std::vector<int> tasks;
  };
  std::vector<Segment> segments_;
  std::vector<std::vector<int>> spare_;  // task lists kept for reuse
  std::vector<int> scratch_;
  std::vector<std::size_t> candidates_;
  std::vector<std::vector<std::size_t>> by_capability_;  // agent shrink: capable segments per capability
  std::vector<char> used_;
};

// A random feasible chromosome: every task to a uniformly chosen capable agent, in random order.
Genes randomChromosome(const glocal::PlanningProblem& problem, glocal::Rng& rng);

}  // namespace glocal_planner
