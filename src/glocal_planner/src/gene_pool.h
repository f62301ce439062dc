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
// sketch points into its parent's genes, so the child holds a reference on the parent's slot
// until written. Memory: at most two populations of chromosomes plus one parent per sketch.
#include <utility>
#include <vector>

#include "glocal_planner/chromosome.h"
#include "glocal_planner/mutations.h"

namespace glocal_planner {

class GenePool {
 public:
  GenePool(std::size_t capacity, std::size_t agents) : agents_(agents) {
    genes_.reserve(capacity);
    starts_.reserve(capacity);
    times_.reserve(capacity);
    sketches_.reserve(capacity);
    free_.reserve(capacity);
  }
  int add(Genes genes) {
    const int slot = freshSlot();
    genes_[slot] = std::move(genes);
    return slot;  // starts and times: the caller fills them
  }
  // A slot for a new chromosome (its old contents are overwritten; the vectors keep their capacity).
  int fresh() { return freshSlot(); }
  void copyTimes(int from, int to) { times_[to] = times_[from]; }
  void ref(int slot) { ++refs_[slot]; }
  void unref(int slot) {
    // Whether a slot dies is a coin flip to the branch predictor: push it always, count it only
    // when it died (free_ has room for every slot).
    const int left = --refs_[slot];
    free_[free_count_] = slot;
    free_count_ += left == 0;
    if ((left == 0) & (parent_[slot] >= 0)) {  // a sketch dropped unwritten
      const int parent = parent_[slot];
      parent_[slot] = -1;
      unref(parent);
    }
  }
  Genes& at(int slot) { return genes_[slot]; }
  Starts& starts(int slot) { return starts_[slot]; }
  double* times(int slot) { return times_[slot].data(); }

  // The slot holds a sketch of a child of `parent` (which it references) instead of genes. The
  // sketch is swapped in, not copied: the caller gets the slot's previous one back as scratch.
  void holdSketch(int slot, int parent, Mutator::Sketch& sketch) {
    ref(parent);
    parent_[slot] = parent;
    std::swap(sketches_[slot], sketch);
  }
  bool sketched(int slot) const { return parent_[slot] >= 0; }
  const Mutator::Sketch& sketch(int slot) const { return sketches_[slot]; }
  // Once the sketch is written into at(slot): the parent's genes are no longer needed.
  void written(int slot) {
    const int parent = parent_[slot];
    parent_[slot] = -1;
    unref(parent);
  }

 private:
  int freshSlot() {
    int slot;
    if (free_count_ == 0) {
      slot = static_cast<int>(genes_.size());
      genes_.emplace_back();
      starts_.emplace_back();
      times_.emplace_back(agents_, 0.0);
      sketches_.emplace_back();
      parent_.push_back(-1);
      refs_.push_back(0);
      free_.push_back(-1);
    } else {
      slot = free_[--free_count_];
    }
    refs_[slot] = 1;
    return slot;
  }
  std::size_t agents_;
  std::vector<Genes> genes_;
  std::vector<Starts> starts_;
  std::vector<std::vector<double>> times_;
  std::vector<Mutator::Sketch> sketches_;
  std::vector<int> parent_;  // per slot: the parent of its sketch, or -1 (genes written)
  std::vector<int> refs_;
  std::vector<int> free_;  // one entry per slot; the free ones are free_[0, free_count_)
  std::size_t free_count_ = 0;
};

}  // namespace glocal_planner
