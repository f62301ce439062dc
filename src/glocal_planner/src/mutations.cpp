#include "glocal_planner/mutations.h"

#include <algorithm>
#include <limits>
#include <utility>

namespace glocal_planner {

namespace {
// Random tries before a mutation gives up: enough to find a legal move in all but degenerate
// capability layouts, small enough to keep a failed mutation cheap.
constexpr int kAttempts = 8;
// The largest shrink table (capabilities x segments) kept with a chromosome: 2 x 4 KiB.
constexpr std::size_t kKeptTableEntries = 1024;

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
  capabilities_ = capabilities;
  needed_.resize(agents + 1);
  masks_.resize(agents + 1);
  sketch_.inserted_s.reserve(agents);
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

void Mutator::touched(int segment_a, int segment_b) {
  change_.all = false;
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
      touched(segment_i, segment_j);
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
    touched(segmentAt(starts, from), destination);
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

void Mutator::fillShrinkTable(const Genes& genes, const Starts& starts, ShrinkTable& table) {
  const std::size_t segments = starts.size();
  // Per segment: the capabilities it has and those its tasks need; the others' is all but its own.
  glocal::CapabilityMask* mask = masks_.data();
  glocal::CapabilityMask* needed = needed_.data();
  for (std::size_t s = 0; s < segments; ++s) {
    mask[s] = agent_capabilities_[codec_.agentOf(genes[starts[s]])];
    needed[s] = 0;
    for (int i = starts[s] + 1; i < segmentEnd(genes, starts, s); ++i)
      needed[s] |= glocal::CapabilityMask{1} << task_capability_[genes[i]];
  }
  table.possible.resize(segments);
  for (std::size_t s = 0; s < segments; ++s) {
    glocal::CapabilityMask others = 0;
    for (std::size_t o = 0; o < segments; ++o) others |= o != s ? mask[o] : 0;
    table.possible[s] = (needed[s] & ~others) == 0;
  }
  table.count.resize(static_cast<std::size_t>(capabilities_));
  table.list.resize(static_cast<std::size_t>(capabilities_) * segments);
  table.position.resize(static_cast<std::size_t>(capabilities_) * segments);
  for (int c = 0; c < capabilities_; ++c) {
    int* list = table.list.data() + static_cast<std::size_t>(c) * segments;
    int* position = table.position.data() + static_cast<std::size_t>(c) * segments;
    int count = 0;
    for (std::size_t s = 0; s < segments; ++s) {
      const bool capable = glocal::canDo(mask[s], c);
      position[s] = capable ? count : -1;
      list[count] = static_cast<int>(s);
      count += capable;
    }
    table.count[c] = count;
  }
  table.valid = true;
}

bool Mutator::shrinkInto(const Genes& genes, const Starts& starts, Genes& to, Starts& to_starts, glocal::Rng& rng) {
  const std::size_t segments = starts.size();
  if (segments < 2) return false;
  // A caller's table is kept only while small (two entries per capability and segment): with many
  // agents and capabilities, one table per chromosome of a population would cost more memory
  // than it saves time.
  const bool keep = table_ != nullptr && static_cast<std::size_t>(capabilities_) * segments <= kKeptTableEntries;
  ShrinkTable& table = keep ? *table_ : scratch_table_;
  if (!keep || !table.valid) fillShrinkTable(genes, starts, table);
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    const auto victim = static_cast<int>(rng.below(static_cast<std::uint32_t>(segments)));
    // Every task of the victim needs another capable agent in the chromosome.
    if (!table.possible[victim]) continue;
    sketch_.victim = victim;
    sketch_.inserted_s.assign(segments, 0.0);
    sketch_.inserted_s[victim] = -std::numeric_limits<double>::infinity();
    // Each task to a capable remaining segment, uniformly: the r-th of them in chromosome order is
    // the r-th of the capability's list once the victim is skipped (branch-free).
    const int* victim_tasks = genes.data() + starts[victim] + 1;
    const int victim_length = segmentLength(genes, starts, static_cast<std::size_t>(victim));
    sketch_.insertions.resize(static_cast<std::size_t>(victim_length));
    Sketch::Insertion* insertion = sketch_.insertions.data();
    for (int k = 0; k < victim_length; ++k) {
      const int task = victim_tasks[k];
      const std::size_t row = static_cast<std::size_t>(task_capability_[task]) * segments;
      const int skipped = table.position[row + static_cast<std::size_t>(victim)];
      const int count = table.count[task_capability_[task]] - (skipped >= 0);
      const int r = static_cast<int>(rng.below(static_cast<std::uint32_t>(count)));
      const int segment = table.list[row + static_cast<std::size_t>(r + ((skipped >= 0) & (r >= skipped)))];
      Sketch::Insertion& ins = insertion[k];
      ins.segment = segment;  // the parent's; build() renumbers
      ins.task = task;
      ins.draw = rng.high32();
      sketch_.inserted_s[segment] += task_duration_[task];
    }
    sketched_ = sketch_shrink_;  // the child is its sketch, written only when asked (build)
    if (!sketched_) build(sketch_, genes, starts, to, to_starts);
    return true;
  }
  return false;
}

void Mutator::build(const Sketch& sketch, const Genes& parent, const Starts& parent_starts, Genes& to,
                    Starts& to_starts) {
  // The parent's segments but the victim, and the insertions renumbered to the child's segments.
  const int victim = sketch.victim;
  sketch_.segments.clear();
  for (std::size_t s = 0; s < parent_starts.size(); ++s) {
    if (static_cast<int>(s) == victim) continue;
    addLayout(codec_.agentOf(parent[parent_starts[s]]), parent.data() + parent_starts[s] + 1,
              segmentLength(parent, parent_starts, s));
  }
  if (&sketch != &sketch_) sketch_.insertions = sketch.insertions;
  for (Sketch::Insertion& ins : sketch_.insertions) ins.segment -= ins.segment > victim;
  assemble(to, to_starts);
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
                     bool sketch_shrink, ShrinkTable* table) {
  sketch_shrink_ = sketch_shrink;
  sketched_ = false;
  table_ = table;
  const bool done = mutate(from, from_starts, to, to_starts, rng);
  sketch_shrink_ = false;
  table_ = nullptr;
  return done;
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
