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
// Slots are not reference-counted: copies of a good plan are most of a population, and a counter
// bumped by every copy is a chain of dependent memory updates. Instead, once a generation is bred,
// sweep() frees every slot of the old one that the new one does not use (mark and sweep).
// Memory: at most two populations of chromosomes plus one parent per sketch.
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
    free_.reserve(capacity);
    mark_.reserve(capacity + 1);
    mark_.push_back(0);  // mark_[0]: where a slot without a sketch parent (-1) marks nothing
  }
  int add(Genes genes) {
    const int slot = fresh();
    genes_[slot] = std::move(genes);
    return slot;  // starts and times: the caller fills them
  }
  // A slot for a new chromosome (its old contents are overwritten; the vectors keep their capacity).
  int fresh() {
    int slot;
    if (free_count_ == 0) {
      slot = static_cast<int>(genes_.size());
      genes_.emplace_back();
      starts_.emplace_back();
      times_.emplace_back(agents_, 0.0);
      sketches_.emplace_back();
      parent_.push_back(-1);
      free_.push_back(-1);
      mark_.push_back(0);
    } else {
      slot = free_[--free_count_];
    }
    parent_[slot] = -1;
    return slot;
  }
  // A slot from fresh() that no individual took (its mutation found no move).
  void release(int slot) { free_[free_count_++] = slot; }
  void copyTimes(int from, int to) { times_[to] = times_[from]; }
  Genes& at(int slot) { return genes_[slot]; }
  Starts& starts(int slot) { return starts_[slot]; }
  double* times(int slot) { return times_[slot].data(); }

  // The slot holds a sketch of a child of `parent` instead of genes. The sketch is swapped in,
  // not copied: the caller gets the slot's previous one back as scratch.
  void holdSketch(int slot, int parent, Mutator::Sketch& sketch) {
    parent_[slot] = parent;
    std::swap(sketches_[slot], sketch);
  }
  Mutator::Sketch& sketch(int slot) { return sketches_[slot]; }
  // Once the sketch is written into at(slot): its parent may no longer be needed (the next sweep).
  void written(int slot) {
    released_.push_back(parent_[slot]);
    parent_[slot] = -1;
  }

  // After `next` was bred from `current`: frees each slot that current's individuals, their
  // sketches' parents or a parent released by written() held, unless next holds it (as an
  // individual or a sketch's parent). Branch-free: every candidate is pushed, counted only when it
  // is unmarked, and marked, so a slot shared by many individuals is freed once.
  void sweep(const std::vector<Individual>& current, const std::vector<Individual>& next) {
    const int stamp = ++stamp_;
    for (const Individual& individual : next) {
      mark_[individual.slot + 1] = stamp;
      mark_[parent_[individual.slot] + 1] = stamp;  // -1 marks mark_[0]
    }
    auto drop = [&](int slot) {
      free_[free_count_] = slot;
      free_count_ += mark_[slot + 1] != stamp;
      mark_[slot + 1] = stamp;
    };
    mark_[0] = stamp;  // "no parent" is never dropped
    for (const Individual& individual : current) {
      drop(individual.slot);
      drop(parent_[individual.slot]);
    }
    for (int parent : released_) drop(parent);
    released_.clear();
  }

 private:
  std::size_t agents_;
  std::vector<Genes> genes_;
  std::vector<Starts> starts_;
  std::vector<std::vector<double>> times_;
  std::vector<Mutator::Sketch> sketches_;
  std::vector<int> parent_;  // per slot: the parent of its sketch, or -1 (genes written)
  std::vector<int> free_;    // one entry per slot; the free ones are free_[0, free_count_)
  std::size_t free_count_ = 0;
  std::vector<int> mark_;      // per slot + 1: the sweep that last marked it
  std::vector<int> released_;  // parents of sketches written since the last sweep
  int stamp_ = 0;
};

}  // namespace glocal_planner
