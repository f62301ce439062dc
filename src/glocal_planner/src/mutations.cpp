#include "glocal_planner/mutations.h"

#include <algorithm>
#include <utility>

namespace glocal_planner {

namespace {
// Random tries before a mutation gives up: enough to find a legal move in all but degenerate
// capability layouts, small enough to keep a failed mutation cheap.
constexpr int kAttempts = 8;

// A random position holding a task gene, or -1 (the chromosome has at least one agent gene, and
// tasks are the large majority of genes, so a few tries nearly always hit).
int randomTaskPosition(const Genes& genes, const GeneCodec& codec, glocal::Rng& rng) {
  for (int i = 0; i < 4 * kAttempts; ++i) {
    const auto p = rng.below(static_cast<std::uint32_t>(genes.size()));
    if (!codec.isAgent(genes[p])) return static_cast<int>(p);
  }
  return -1;
}
}  // namespace

Mutator::Mutator(const glocal::PlanningProblem& problem) : codec_(static_cast<int>(problem.tasks.size())) {
  for (const auto& a : problem.agents) agent_capabilities_.push_back(a.capabilities);
  int capabilities = 0;
  for (const auto& t : problem.tasks) {
    task_capability_.push_back(t.capability);
    task_duration_.push_back(t.duration_s);
    capabilities = std::max(capabilities, t.capability + 1);
  }
  // Capacity for the largest chromosome up front: the steady state never allocates.
  const std::size_t agents = problem.agents.size();
  const std::size_t genes = problem.tasks.size() + agents;
  by_capability_.resize(static_cast<std::size_t>(capabilities) * (agents + 1));
  masks_.resize(agents + 1);
  capable_count_.resize(capabilities);
  unused_.reserve(agents);
  sketch_.segments.reserve(agents + 1);
  sketch_.insertions.reserve(problem.tasks.size());
  for (auto* v : {&kept_, &displaced_, &candidates_}) v->reserve(genes);
  slot_.resize(genes);
  placed_index_.reserve(problem.tasks.size());
  placed_task_.reserve(problem.tasks.size());
  out_.reserve(genes);
  out_starts_.reserve(agents);
}

void Mutator::touched(const Genes& genes, const Starts& starts, int segment_a, int segment_b) {
  change_.all = false;
  change_.agents[0] = codec_.agentOf(genes[starts[segment_a]]);
  change_.agents[1] = codec_.agentOf(genes[starts[segment_b]]);
  change_.segments[0] = segment_a;
  change_.segments[1] = segment_b;
  change_.count = segment_a == segment_b ? 1 : 2;
}

bool Mutator::taskSwap(Genes& genes, Starts& starts, glocal::Rng& rng) {
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    const int i = randomTaskPosition(genes, codec_, rng);
    const int j = randomTaskPosition(genes, codec_, rng);
    if (i < 0 || j < 0 || i == j) continue;
    const int segment_i = segmentAt(starts, i), segment_j = segmentAt(starts, j);
    const int owner_i = codec_.agentOf(genes[starts[segment_i]]);
    const int owner_j = codec_.agentOf(genes[starts[segment_j]]);
    if (owner_i == owner_j || (capable(owner_i, genes[j]) && capable(owner_j, genes[i]))) {
      std::swap(genes[i], genes[j]);  // agent genes stay where they are
      touched(genes, starts, segment_i, segment_j);
      return true;
    }
  }
  return false;
}

bool Mutator::taskInsert(Genes& genes, Starts& starts, glocal::Rng& rng) {
  if (genes.size() < 3) return false;  // one agent and one task: nowhere else to go
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    const int from = randomTaskPosition(genes, codec_, rng);
    if (from < 0) continue;
    // Final position of the task, never 0 (the first gene stays an agent gene).
    const int to = 1 + static_cast<int>(rng.below(static_cast<std::uint32_t>(genes.size() - 1)));
    if (to == from) continue;
    // Owner at the destination: the last agent gene before it once the task has moved. Moving
    // right, the genes up to `to` shift left over the hole (genes[from] is a task, so that is the
    // last agent gene at or before `to` now); moving left, those from `to` shift right.
    // Segments keep their order, so their indices are the same after the move.
    const int destination = segmentAt(starts, to > from ? to : to - 1);
    if (!capable(codec_.agentOf(genes[starts[destination]]), genes[from])) continue;
    touched(genes, starts, segmentAt(starts, from), destination);
    if (to > from) {
      std::rotate(genes.begin() + from, genes.begin() + from + 1, genes.begin() + to + 1);
      for (int& s : starts) s -= (s > from) & (s <= to);  // agent genes in (from, to] moved left
    } else {
      std::rotate(genes.begin() + to, genes.begin() + from, genes.begin() + from + 1);
      for (int& s : starts) s += (s >= to) & (s < from);  // agent genes in [to, from) moved right
    }
    return true;
  }
  return false;
}

int Mutator::layOut(Starts& starts) {
  for (Sketch::Segment& l : sketch_.segments) l.final_length = l.length;
  for (Sketch::Insertion& ins : sketch_.insertions) {
    Sketch::Segment& l = sketch_.segments[ins.segment];
    ins.position = static_cast<int>(glocal::Rng::scale(ins.draw, static_cast<std::uint32_t>(l.final_length + 1)));
    ++l.final_length;
  }
  // Lay the segments out, and give each a bucket for its insertions.
  starts.resize(sketch_.segments.size());
  int total = 0, bucketed = 0;
  for (std::size_t s = 0; s < sketch_.segments.size(); ++s) {
    Sketch::Segment& l = sketch_.segments[s];
    starts[s] = total;
    l.start = total + 1;
    l.bucket = l.next = bucketed;
    bucketed += l.final_length - l.length;
    total += 1 + l.final_length;
  }
  return total;
}

void Mutator::assemble(Genes& to, Starts& starts) {
  const int total = layOut(starts);
  auto& layout = sketch_.segments;
  // The insertions by segment, draw order kept within each. Indices and tasks in separate arrays:
  // the index pass below rewrites indices in place, and a wide read of a just-written narrower
  // field stalls the pipeline (store forwarding).
  placed_index_.resize(sketch_.insertions.size());
  placed_task_.resize(sketch_.insertions.size());
  for (const Sketch::Insertion& ins : sketch_.insertions) {
    const int at = layout[ins.segment].next++;
    placed_index_[at] = ins.position;
    placed_task_[at] = ins.task;
  }
  to.resize(static_cast<std::size_t>(total));
  for (const Sketch::Segment& l : layout) {
    int* out = to.data() + l.start;
    out[-1] = codec_.geneOf(l.agent);
    int* index = placed_index_.data() + l.bucket;
    int* task = placed_task_.data() + l.bucket;
    const int k = l.final_length - l.length;
    // Where each inserted task ends up: every later insertion into this segment at or before its
    // current index moves it one place right (a segment gets one or two, so this is short).
    for (int a = 0; a < k; ++a) {
      int final_index = index[a];
      for (int c = a + 1; c < k; ++c) final_index += index[c] <= final_index;
      index[a] = final_index;
    }
    // The inserted tasks at their slots, the source tasks in order in the others: one pass
    // without a branch per gene (where insertions fall is random, so branches mispredict).
    int* __restrict mark = slot_.data();
    const int final_length = l.final_length;
    std::fill(mark, mark + final_length, -1);
    for (int a = 0; a < k; ++a) mark[index[a]] = task[a];
    const int* __restrict source = l.tasks;
    if (l.length == 0) {
      std::copy(mark, mark + final_length, out);
      continue;
    }
    const int last = l.length - 1;
    int next = 0;
    for (int i = 0; i < final_length; ++i) {
      const int m = mark[i];
      const int inserted = ~(m >> 31);  // all ones where a task was inserted (m >= 0)
      const int s = source[next < last ? next : last];
      out[i] = (m & inserted) | (s & ~inserted);
      next += 1 + inserted;
    }
  }
  change_.all = true;
  change_.count = 0;
}

bool Mutator::growInto(const Genes& genes, const Starts& starts, Genes& to, Starts& to_starts, glocal::Rng& rng) {
  // The chromosome has one agent gene per agent used: all used, nothing to grow.
  const int agents = static_cast<int>(agent_capabilities_.size());
  if (starts.size() >= static_cast<std::size_t>(agents)) return false;
  unused_.clear();
  for (int a = 0; a < agents; ++a) {
    bool used = false;
    for (int s : starts) used = used || genes[s] == codec_.geneOf(a);
    if (!used) unused_.push_back(a);
  }
  const int agent = unused_[rng.below(static_cast<std::uint32_t>(unused_.size()))];
  // Insertion point in [1, size]: the new agent gene goes before genes[at]. The donor is the
  // segment `at` falls into (the last agent gene before it), and keeps its tasks before `at`.
  const int at = 1 + static_cast<int>(rng.below(static_cast<std::uint32_t>(genes.size())));
  const auto donor = static_cast<std::size_t>(segmentAt(starts, at - 1));
  const int offset = at - starts[donor] - 1;
  // The new agent takes the donor's tail, keeping the tasks it can do in order; the others go to
  // random capable agents already in the chromosome (the donor is one, so there always is one).
  const int* tail = genes.data() + at;
  kept_.clear();
  displaced_.clear();
  for (int k = 0; k < segmentLength(genes, starts, donor) - offset; ++k) {
    (capable(agent, tail[k]) ? kept_ : displaced_).push_back(tail[k]);
  }
  clearSketch();
  for (std::size_t s = 0; s < starts.size(); ++s) {
    const int owner = codec_.agentOf(genes[starts[s]]);
    const int* tasks = genes.data() + starts[s] + 1;
    if (s != donor) {
      addLayout(owner, tasks, segmentLength(genes, starts, s));
      continue;
    }
    addLayout(owner, tasks, offset);
    addLayout(agent, kept_.data(), static_cast<int>(kept_.size()));
  }
  for (int task : displaced_) {
    candidates_.clear();
    for (std::size_t s = 0; s < sketch_.segments.size(); ++s) {
      const int owner = sketch_.segments[s].agent;
      if (owner != agent && capable(owner, task)) candidates_.push_back(static_cast<int>(s));
    }
    drawInsertion(candidates_[rng.below(static_cast<std::uint32_t>(candidates_.size()))], task, rng);
  }
  assemble(to, to_starts);
  return true;
}

bool Mutator::shrinkInto(const Genes& genes, const Starts& starts, Genes& to, Starts& to_starts, glocal::Rng& rng) {
  const std::size_t segments = starts.size();
  if (segments < 2) return false;
  // Each segment's capabilities, looked up once for every attempt and pass below.
  glocal::CapabilityMask* mask = masks_.data();
  glocal::CapabilityMask all = 0;
  for (std::size_t s = 0; s < segments; ++s) all |= mask[s] = agent_capabilities_[codec_.agentOf(genes[starts[s]])];
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    const std::size_t victim = rng.below(static_cast<std::uint32_t>(segments));
    // Every task of the victim needs another capable agent in the chromosome: the capabilities it
    // needs against the others' (no early exit: nearly every victim passes).
    glocal::CapabilityMask others = 0, needed = 0;
    for (std::size_t s = 0; s < segments; ++s) others |= s != victim ? mask[s] : 0;
    const int* victim_tasks = genes.data() + starts[victim] + 1;
    const int victim_length = segmentLength(genes, starts, victim);
    for (int k = 0; k < victim_length; ++k) needed |= glocal::CapabilityMask{1} << task_capability_[victim_tasks[k]];
    if ((needed & ~others) != 0) continue;
    clearSketch();
    for (std::size_t s = 0; s < segments; ++s) {
      if (s != victim) addLayout(codec_.agentOf(genes[starts[s]]), genes.data() + starts[s] + 1, segmentLength(genes, starts, s));
    }
    // Capable remaining agents per capability, in chromosome order (the segment set no longer
    // changes below, so one pass serves every task). Branch-free: always store, count if capable;
    // capability by capability, so the count stays in a register instead of a chain through memory.
    // Child segment k is parent segment k, or k + 1 from the victim on.
    const std::size_t stride = segments - 1;
    std::copy(mask + victim + 1, mask + segments, mask + victim);
    for (std::size_t c = 0; c < capable_count_.size(); ++c) {
      int* capable = by_capability_.data() + c * stride;
      int count = 0;
      for (std::size_t k = 0; k < stride; ++k) {
        capable[count] = static_cast<int>(k);
        count += static_cast<int>((mask[k] >> c) & 1u);
      }
      capable_count_[c] = count;
    }
    for (int k = 0; k < victim_length; ++k) {
      const int task = victim_tasks[k];
      const auto c = static_cast<std::size_t>(task_capability_[task]);
      drawInsertion(by_capability_[c * stride + rng.below(static_cast<std::uint32_t>(capable_count_[c]))], task, rng);
    }
    sketched_ = sketch_shrink_;  // the child is its sketch, written only when asked (build)
    if (!sketched_) assemble(to, to_starts);
    return true;
  }
  return false;
}

bool Mutator::agentGrow(Genes& genes, Starts& starts, glocal::Rng& rng) {
  if (!growInto(genes, starts, out_, out_starts_, rng)) return false;
  genes.swap(out_);
  starts.swap(out_starts_);
  return true;
}

bool Mutator::agentShrink(Genes& genes, Starts& starts, glocal::Rng& rng) {
  if (!shrinkInto(genes, starts, out_, out_starts_, rng)) return false;
  genes.swap(out_);
  starts.swap(out_starts_);
  return true;
}

bool Mutator::mutate(const Genes& from, const Starts& from_starts, Genes& to, Starts& to_starts, glocal::Rng& rng,
                     bool sketch_shrink) {
  sketch_shrink_ = sketch_shrink;
  sketched_ = false;
  const bool done = mutate(from, from_starts, to, to_starts, rng);
  sketch_shrink_ = false;
  return done;
}

void Mutator::build(Sketch& sketch, Genes& to, Starts& starts) {
  // Swapped in and back out rather than copied; assemble() only writes the segments' scratch.
  if (&sketch != &sketch_) std::swap(sketch, sketch_);
  assemble(to, starts);
  if (&sketch != &sketch_) std::swap(sketch, sketch_);
}

bool Mutator::mutate(const Genes& from, const Starts& from_starts, Genes& to, Starts& to_starts, glocal::Rng& rng) {
  // Grow and shrink build the child from the parent; swap and insert edit a copy, made only when
  // one of them is tried.
  bool copied = false;
  auto copy = [&] {
    if (copied) return;
    to = from;  // assignment keeps the child's capacity
    to_starts = from_starts;
    copied = true;
  };
  const auto first = rng.below(4);
  for (std::uint32_t k = 0; k < 4; ++k) {
    bool done = false;
    switch ((first + k) % 4) {
      case 0: copy(); done = taskSwap(to, to_starts, rng); break;
      case 1: copy(); done = taskInsert(to, to_starts, rng); break;
      case 2: done = growInto(from, from_starts, to, to_starts, rng); break;
      default: done = shrinkInto(from, from_starts, to, to_starts, rng); break;
    }
    if (done) return true;
  }
  return false;
}

bool Mutator::mutate(Genes& genes, Starts& starts, glocal::Rng& rng) {
  const Genes from = genes;
  const Starts from_starts = starts;
  return mutate(from, from_starts, genes, starts, rng);
}

}  // namespace glocal_planner
