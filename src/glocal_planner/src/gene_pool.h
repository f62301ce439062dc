#pragma once
// The GA's chromosome store (genetic_planner.cpp's only). Chromosomes live in a pool and
// individuals share them until mutated: selection copies a slot number, only a mutation writes
// genes (into a recycled slot, reusing its memory). Each slot also keeps its agent gene positions
// and route times (one per agent), so a mutation neither scans for agent genes nor re-times routes
// it did not touch.
//
// A slot may also hold a child not yet written: an agent shrink's sketch (the parent's segments
// plus the tasks inserted into them), with a lower bound on its objective. Nearly every shrink
// child is worse than the population and never chosen as a parent, so it is never written or
// timed; the first comparison the bound cannot decide writes it (GeneticPlanner's Children). The
// sketch points into its parent's genes, so the parent's slot lives as long as the sketch.
//
// Slots are neither reference-counted nor swept: copies of a good plan are most of a
// population, and a counter bumped by every copy is a chain of dependent memory updates. Instead
// each slot carries the last generation that holds it (a plain store per copy, keep()), and a slot
// is free once two generations have passed it by: while generation g is bred from g - 1, the slots
// of g - 1 (and the parents of its sketches, kept with it) are in use and everything older is free.
// fresh() finds one with a cursor that walks the pool. Memory: at most two populations of
// chromosomes plus one parent per sketch.
#include <utility>
#include <vector>

#include "glocal_planner/chromosome.h"
#include "glocal_planner/mutations.h"

namespace glocal_planner {

struct Individual {
  int slot = -1;
  bool sketched = false;  // an agent shrink's child not yet written
  double fitness = 0.0;   // the objective, lower is better; of a sketched child, a lower bound
};

class GenePool {
 public:
  GenePool(std::size_t capacity, std::size_t agents) : agents_(agents) {
    genes_.reserve(capacity);
    starts_.reserve(capacity);
    times_.reserve(capacity);
    sketches_.reserve(capacity);
    tables_.reserve(capacity);
    parent_.reserve(capacity);
    generation_.reserve(capacity);
  }
  // The generation being made from here on (the initial population is generation 1).
  void beginGeneration() { ++now_; }
  int add(Genes genes) {
    const int slot = fresh();
    genes_[slot] = std::move(genes);
    return slot;  // starts and times: the caller fills them
  }
  // A slot for a new chromosome of this generation (its old contents are overwritten; the vectors
  // keep their capacity).
  int fresh() {
    const std::size_t size = genes_.size();
    for (std::size_t probe = 0; probe < size; ++probe) {
      if (++cursor_ >= size) cursor_ = 0;
      if (generation_[cursor_] + 1 < now_) return claim(static_cast<int>(cursor_));
    }
    genes_.emplace_back();
    starts_.emplace_back();
    times_.emplace_back(agents_, 0.0);
    sketches_.emplace_back();
    tables_.emplace_back();
    parent_.push_back(-1);
    generation_.push_back(0);
    return claim(static_cast<int>(size));
  }
  // A slot from fresh() that no individual took (its mutation found no move).
  void release(int slot) { generation_[slot] = 0; }
  // This generation holds the slot too (an elite, a tournament winner copied).
  void keep(int slot) { generation_[slot] = now_; }
  void copyTimes(int from, int to) { times_[to] = times_[from]; }
  Genes& at(int slot) { return genes_[slot]; }
  Starts& starts(int slot) { return starts_[slot]; }
  double* times(int slot) { return times_[slot].data(); }

  // The slot holds a sketch of a child of `parent` instead of genes; the parent lives as long as
  // the sketch's generation. The sketch is swapped in, not copied: the caller gets the slot's
  // previous one back as scratch.
  void holdSketch(int slot, int parent, Mutator::Sketch& sketch) {
    keep(parent);
    parent_[slot] = parent;
    std::swap(sketches_[slot], sketch);
  }
  Mutator::Sketch& sketch(int slot) { return sketches_[slot]; }
  int parent(int slot) const { return parent_[slot]; }
  // The slot's shrink table (Mutator::mutate fills it on first use; a claimed slot's is stale).
  ShrinkTable& shrinkTable(int slot) { return tables_[slot]; }
  // Once the sketch is written into at(slot): the parent's genes are no longer needed.
  void written(int slot) { parent_[slot] = -1; }

 private:
  int claim(int slot) {
    generation_[slot] = now_;
    parent_[slot] = -1;
    tables_[slot].valid = false;
    return slot;
  }
  std::size_t agents_;
  std::vector<Genes> genes_;
  std::vector<Starts> starts_;
  std::vector<std::vector<double>> times_;
  std::vector<Mutator::Sketch> sketches_;
  std::vector<ShrinkTable> tables_;
  std::vector<int> parent_;      // per slot: the parent of its sketch, or -1 (genes written)
  std::vector<int> generation_;  // per slot: the last generation that holds it (0: none)
  std::size_t cursor_ = 0;
  int now_ = 1;
};

}  // namespace glocal_planner
