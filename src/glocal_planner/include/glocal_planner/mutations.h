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
  bool taskSwap(Genes& genes, glocal::Rng& rng);
  // Move one task gene to another place (within one agent or to another).
  bool taskInsert(Genes& genes, glocal::Rng& rng);
  // Add an unused agent gene at a random place; it takes the tasks up to the next agent gene, and
  // those it cannot do are randomly re-allocated to capable agents.
  bool agentGrow(Genes& genes, glocal::Rng& rng);
  // Remove an agent gene; its tasks are randomly re-allocated to capable remaining agents.
  bool agentShrink(Genes& genes, glocal::Rng& rng);
  // One of the four, chosen uniformly; falls through to the others if the pick finds no move.
  bool mutate(Genes& genes, glocal::Rng& rng);
  // The routes the last mutation that returned true changed.
  const Change& lastChange() const { return change_; }

 private:
  int ownerAt(const Genes& genes, std::size_t position) const;
  bool capable(int agent, int task) const {
    return glocal::canDo(agent_capabilities_[agent], task_capability_[task]);
  }
  void touched(int a, int b);
  // Agent genes of `genes`, in order: segment s is agent seg_agent_[s], its gene at seg_begin_[s],
  // followed by seg_length_[s] task genes.
  void scanSegments(const Genes& genes);
  // The mutated chromosome is laid out as a list of segments (agent, source tasks) plus random
  // insertions drawn in the paper's order; assemble() writes it in one pass into a second buffer
  // and swaps it in, so grow and shrink work on flat arrays and allocate nothing once warm.
  void addLayout(int agent, const int* tasks, int length) { layout_.push_back({agent, tasks, length, length, 0, 0}); }
  void drawInsertion(int segment, int task, glocal::Rng& rng) {
    // Position among the segment's tasks as they stand after the earlier insertions, exactly as
    // inserting into that segment's list one task at a time would draw it.
    Layout& l = layout_[segment];
    const int position = static_cast<int>(rng.below(static_cast<std::uint32_t>(l.final_length + 1)));
    ++l.final_length;
    insertions_.push_back({segment, position, task});
  }
  void assemble(Genes& genes);

  GeneCodec codec_;
  std::vector<glocal::CapabilityMask> agent_capabilities_;
  std::vector<int> task_capability_;
  Change change_;
  // Scratch space reused between calls (no allocation in the steady state).
  std::vector<int> seg_agent_, seg_begin_, seg_length_;  // sized agents + 2; segments_ in use
  std::size_t segments_ = 0;
  struct Layout {
    int agent;
    const int* tasks;
    int length;  // source tasks
    int final_length;  // after the insertions drawn so far
    int start;         // assemble(): where its tasks begin in out_
    int filled;        // assemble(): tasks written so far
  };
  std::vector<Layout> layout_;
  struct Insertion {
    int segment, position, task;
  };
  std::vector<Insertion> insertions_;
  std::vector<int> kept_, displaced_, unused_, candidates_;
  // Agent shrink: capable segments per capability, by_capability_[c * segments + k] for
  // k < capable_count_[c].
  std::vector<int> by_capability_, capable_count_;
  std::vector<int> final_starts_;  // agent gene positions after assemble(), for Change::starts
  Genes out_;
};

// A random feasible chromosome: every task to a uniformly chosen capable agent, in random order.
Genes randomChromosome(const glocal::PlanningProblem& problem, glocal::Rng& rng);

}  // namespace glocal_planner
