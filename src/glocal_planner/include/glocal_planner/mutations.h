#pragma once
// The paper's four mutations (section V), each keeping the chromosome feasible (every task only
// after an agent with its capability). Each returns false, leaving the genes unchanged, when it
// finds no legal move within a few random tries. Every operator takes the chromosome's agent gene
// positions (Starts) and keeps them up to date, so none has to scan the genes for them.
#include <vector>

#include "glocal_core/planning_problem.h"
#include "glocal_core/rng.h"
#include "glocal_planner/chromosome.h"
#include "glocal_planner/random_chromosomes.h"  // randomChromosome, with the mutations before it
#include "glocal_planner/shrink_table.h"

namespace glocal_planner {

class Mutator {
 public:
  explicit Mutator(const glocal::PlanningProblem& problem);

  // Swap two task genes (within one agent or between two).
  bool taskSwap(Genes& genes, Starts& starts, glocal::Rng& rng);
  // Move one task gene to another place (within one agent or to another).
  bool taskInsert(Genes& genes, Starts& starts, glocal::Rng& rng);
  // Add an unused agent gene at a random place; it takes the tasks up to the next agent gene, and
  // those it cannot do are randomly re-allocated to capable agents.
  bool agentGrow(Genes& genes, Starts& starts, glocal::Rng& rng);
  // Remove an agent gene; its tasks are randomly re-allocated to capable remaining agents.
  bool agentShrink(Genes& genes, Starts& starts, glocal::Rng& rng);
  // One of the four, chosen uniformly; falls through to the others if the pick finds no move.
  bool mutate(Genes& genes, Starts& starts, glocal::Rng& rng);
  // The same, writing the mutated child of `from` into `to` (the GA's form: grow and shrink then
  // build the child straight from the parent, with no copy to edit). `to` is unspecified when it
  // returns false.
  bool mutate(const Genes& from, const Starts& from_starts, Genes& to, Starts& to_starts, glocal::Rng& rng);
  // The routes the last mutation that returned true changed.
  const Change& lastChange() const { return change_; }

  // A grown or shrunk child described rather than written. For assemble(): the segments it keeps
  // (agent, source tasks in the parent, in order) and the tasks inserted into them, in draw order.
  // An agent shrink's sketch, as the GA keeps it, is only the victim (a segment of the parent)
  // and the insertions, whose segments are the parent's; build() lays it out from the parent.
  struct Sketch {
    struct Segment {
      int agent;
      const int* tasks;
      int length;        // source tasks
      int final_length;  // after the insertions (set by assemble())
      int start;         // assemble(): where its tasks begin in the child
      int bucket, next;  // assemble(): its insertions in placed_*, and the next free entry there
    };
    struct Insertion {
      int segment, task;
      // The position among the segment's tasks as they stand after the earlier insertions, drawn
      // as Rng::below(their count + 1); kept as the raw draw (Rng::high32) and scaled when the
      // child is written (assemble: into `position`), since only then are the counts needed.
      std::uint32_t draw;
      int position;
    };
    std::vector<Segment> segments;
    std::vector<Insertion> insertions;
    int victim = -1;  // an agent shrink's: the parent segment removed
    // An agent shrink's: per parent segment, the durations of the tasks it receives [s]
    // (-infinity for the victim), for Evaluator::shrinkBound.
    std::vector<double> inserted_s;
  };
  // mutate() with sketch_shrink: an agent shrink stops at its sketch (sketched() is then true and
  // `to` is untouched); every other mutation is written as usual. build() writes a sketch out.
  // With `table` (the parent's, kept by the caller: filled here on first use), a shrink reads the
  // parent's capabilities from it instead of working them out.
  bool mutate(const Genes& from, const Starts& from_starts, Genes& to, Starts& to_starts, glocal::Rng& rng,
              bool sketch_shrink, ShrinkTable* table = nullptr);
  bool sketched() const { return sketched_; }
  // The last sketch. The caller may swap it out (the mutator refills whatever it is given back).
  Sketch& sketch() { return sketch_; }
  // Writes an agent shrink's sketch of a child of `parent` into `to` (`sketch` keeps its victim and
  // insertions).
  void build(const Sketch& sketch, const Genes& parent, const Starts& parent_starts, Genes& to, Starts& to_starts);
  void fillShrinkTable(const Genes& genes, const Starts& starts, ShrinkTable& table);

 private:
  // Index of the segment holding gene `position`: the last agent gene at or before it.
  static int segmentAt(const Starts& starts, int position) {
    int count = 0;
    for (int s : starts) count += s <= position;  // branch-free: at most one per agent
    return count - 1;
  }
  static int segmentLength(const Genes& genes, const Starts& starts, std::size_t s) {
    return segmentEnd(genes, starts, s) - starts[s] - 1;
  }
  bool capable(int agent, int task) const {
    return glocal::canDo(agent_capabilities_[agent], task_capability_[task]);
  }
  void touched(int segment_a, int segment_b);
  // A grown or shrunk chromosome is described as a sketch (its segments plus random insertions
  // drawn in the paper's order); assemble() then works out where each inserted task ends up and
  // writes the child in one branch-free pass straight from the parent, so grow and shrink work on
  // flat arrays and allocate nothing once warm.
  // Fields written in place: a braced temporary is built with narrow stores and copied with wide
  // loads, which stalls on store forwarding in this hot path.
  void addLayout(int agent, const int* tasks, int length) {
    Sketch::Segment& l = sketch_.segments.emplace_back();
    l.agent = agent;
    l.tasks = tasks;
    l.length = l.final_length = length;
  }
  void drawInsertion(int segment, int task, glocal::Rng& rng) {
    // The draw of its position, exactly where inserting into that segment's list one task at a
    // time would draw it (see Sketch::Insertion).
    Sketch::Insertion& ins = sketch_.insertions.emplace_back();
    ins.segment = segment;
    ins.task = task;
    ins.draw = rng.high32();
  }
  // assemble()'s first step: each insertion's position, each segment's final length and place
  // in the child; returns the child's length.
  int layOut(Starts& starts);
  void clearSketch() {
    sketch_.segments.clear();
    sketch_.insertions.clear();
  }
  void assemble(Genes& to, Starts& starts);  // writes the child of sketch_
  bool growInto(const Genes& genes, const Starts& starts, Genes& to, Starts& to_starts, glocal::Rng& rng);
  bool shrinkInto(const Genes& genes, const Starts& starts, Genes& to, Starts& to_starts, glocal::Rng& rng);

  GeneCodec codec_;
  std::vector<glocal::CapabilityMask> agent_capabilities_;
  std::vector<int> task_capability_;
  std::vector<double> task_duration_;  // [s]
  Change change_;
  bool sketch_shrink_ = false, sketched_ = false;
  // Scratch space reused between calls (no allocation in the steady state).
  Sketch sketch_;
  // assemble(): the insertions bucketed by segment: drawn position, then final index; and task.
  std::vector<int> placed_index_, placed_task_;
  std::vector<int> kept_, displaced_, unused_, candidates_;
  std::vector<int> slot_;  // assemble(): per slot of a segment, the task inserted there or -1
  int capabilities_ = 0;
  ShrinkTable* table_ = nullptr;  // mutate()'s: the parent's, or null (then scratch_table_)
  ShrinkTable scratch_table_;
  std::vector<glocal::CapabilityMask> needed_, masks_;  // fillShrinkTable's scratch, per segment
  Genes out_;  // agentGrow/agentShrink in place: the child, then swapped in
  Starts out_starts_;
};

}  // namespace glocal_planner
