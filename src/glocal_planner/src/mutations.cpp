#include "glocal_planner/mutations.h"

#include <algorithm>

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
    capabilities = std::max(capabilities, t.capability + 1);
  }
  by_capability_.resize(static_cast<std::size_t>(capabilities) * (problem.agents.size() + 1));
  capable_count_.resize(capabilities);
  // Capacity for the largest chromosome up front: the steady state never allocates.
  const std::size_t agents = problem.agents.size();
  for (auto* v : {&seg_agent_, &seg_begin_, &seg_length_, &final_starts_}) v->resize(agents + 2);
  unused_.reserve(agents);
  layout_.reserve(agents + 1);
  insertions_.reserve(problem.tasks.size());
  for (auto* v : {&kept_, &displaced_, &candidates_}) v->reserve(problem.tasks.size() + agents);
  out_.reserve(problem.tasks.size() + agents);
}

int Mutator::ownerAt(const Genes& genes, std::size_t position) const {
  for (std::size_t i = position + 1; i-- > 0;) {
    if (codec_.isAgent(genes[i])) return codec_.agentOf(genes[i]);
  }
  return -1;
}

void Mutator::touched(int a, int b) {
  change_.all = false;
  change_.starts = nullptr;
  change_.agents[0] = a;
  change_.agents[1] = b;
  change_.count = a == b ? 1 : 2;
}

bool Mutator::taskSwap(Genes& genes, glocal::Rng& rng) {
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    const int i = randomTaskPosition(genes, codec_, rng);
    const int j = randomTaskPosition(genes, codec_, rng);
    if (i < 0 || j < 0 || i == j) continue;
    const int owner_i = ownerAt(genes, i);
    const int owner_j = ownerAt(genes, j);
    if (owner_i == owner_j || (capable(owner_i, genes[j]) && capable(owner_j, genes[i]))) {
      std::swap(genes[i], genes[j]);
      touched(owner_i, owner_j);
      return true;
    }
  }
  return false;
}

bool Mutator::taskInsert(Genes& genes, glocal::Rng& rng) {
  if (genes.size() < 3) return false;  // one agent and one task: nowhere else to go
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    const int from = randomTaskPosition(genes, codec_, rng);
    if (from < 0) continue;
    // Final position of the task, never 0 (the first gene stays an agent gene).
    const int to = 1 + static_cast<int>(rng.below(static_cast<std::uint32_t>(genes.size() - 1)));
    if (to == from) continue;
    // Owner at the destination: the last agent gene before it once the task has moved. Moving
    // right, the genes up to `to` shift left over the hole; moving left, those from `to` shift right.
    int owner = -1;
    if (to > from) {
      for (int k = to; k >= 0 && owner < 0; --k) {
        if (k != from && codec_.isAgent(genes[k])) owner = codec_.agentOf(genes[k]);
      }
    } else {
      owner = ownerAt(genes, to - 1);
    }
    if (!capable(owner, genes[from])) continue;
    touched(ownerAt(genes, from), owner);
    if (to > from) std::rotate(genes.begin() + from, genes.begin() + from + 1, genes.begin() + to + 1);
    else std::rotate(genes.begin() + to, genes.begin() + from, genes.begin() + from + 1);
    return true;
  }
  return false;
}

void Mutator::scanSegments(const Genes& genes) {
  // Fixed-size arrays and a count instead of push_back: this runs on every grow and shrink.
  // Branch-free: an agent gene is rare and unpredictable, so store every position and advance the
  // count only on agent genes (seg_begin_ has one spare entry for the store past the last).
  const int size = static_cast<int>(genes.size());
  const int* g = genes.data();
  int* begin = seg_begin_.data();
  const int task_count = codec_.taskCount();
  int count = 0;
  for (int i = 0; i < size; ++i) {
    begin[count] = i;
    count += g[i] >= task_count;
  }
  segments_ = count;
  for (int s = 0; s < count; ++s) seg_agent_[s] = codec_.agentOf(g[begin[s]]);
  for (int s = 0; s < count; ++s) seg_length_[s] = (s + 1 < count ? seg_begin_[s + 1] : size) - seg_begin_[s] - 1;
}

void Mutator::assemble(Genes& genes) {
  std::size_t total = 0;
  for (const Layout& l : layout_) total += 1 + static_cast<std::size_t>(l.final_length);
  out_.resize(total);
  int start = 0;
  int segment = 0;
  for (Layout& l : layout_) {
    final_starts_[segment++] = start;
    out_[start] = codec_.geneOf(l.agent);
    std::copy(l.tasks, l.tasks + l.length, out_.begin() + start + 1);
    l.start = start + 1;
    l.filled = l.length;
    start += 1 + l.final_length;
  }
  // Replay the insertions in draw order inside each segment's final extent.
  for (const Insertion& ins : insertions_) {
    Layout& l = layout_[ins.segment];
    int* tasks = out_.data() + l.start;
    // A short shift (a few genes): a plain loop beats a memmove call here.
    for (int k = l.filled; k > ins.position; --k) tasks[k] = tasks[k - 1];
    tasks[ins.position] = ins.task;
    ++l.filled;
  }
  genes.swap(out_);  // the old buffer becomes next call's scratch
  change_.all = true;
  change_.count = 0;
  change_.starts = final_starts_.data();
  change_.segments = segment;
}

bool Mutator::agentGrow(Genes& genes, glocal::Rng& rng) {
  // The chromosome has one gene per task plus one per agent used: all used, nothing to grow.
  const int agents = static_cast<int>(agent_capabilities_.size());
  if (genes.size() >= static_cast<std::size_t>(codec_.taskCount() + agents)) return false;
  scanSegments(genes);
  const auto first = seg_agent_.begin(), last = first + segments_;
  unused_.clear();
  for (int a = 0; a < agents; ++a) {
    if (std::find(first, last, a) == last) unused_.push_back(a);
  }
  const int agent = unused_[rng.below(static_cast<std::uint32_t>(unused_.size()))];
  // Insertion point in [1, size]: the new agent gene goes before genes[at].
  const int at = 1 + static_cast<int>(rng.below(static_cast<std::uint32_t>(genes.size())));
  // The donor segment `at` falls into, and how many of its tasks stay with it.
  std::size_t donor = 0;
  while (donor + 1 < segments_ && at > seg_begin_[donor + 1]) ++donor;
  const int offset = at - seg_begin_[donor] - 1;
  // The new agent takes the donor's tail, keeping the tasks it can do in order; the others go to
  // random capable agents already in the chromosome (the donor is one, so there always is one).
  const int* tail = genes.data() + at;
  kept_.clear();
  displaced_.clear();
  for (int k = 0; k < seg_length_[donor] - offset; ++k) (capable(agent, tail[k]) ? kept_ : displaced_).push_back(tail[k]);
  layout_.clear();
  insertions_.clear();
  for (std::size_t s = 0; s < segments_; ++s) {
    const int* tasks = genes.data() + seg_begin_[s] + 1;
    if (s != donor) {
      addLayout(seg_agent_[s], tasks, seg_length_[s]);
      continue;
    }
    addLayout(seg_agent_[s], tasks, offset);
    addLayout(agent, kept_.data(), static_cast<int>(kept_.size()));
  }
  for (int task : displaced_) {
    candidates_.clear();
    for (std::size_t s = 0; s < layout_.size(); ++s) {
      if (layout_[s].agent != agent && capable(layout_[s].agent, task)) candidates_.push_back(static_cast<int>(s));
    }
    drawInsertion(candidates_[rng.below(static_cast<std::uint32_t>(candidates_.size()))], task, rng);
  }
  assemble(genes);
  return true;
}

bool Mutator::agentShrink(Genes& genes, glocal::Rng& rng) {
  scanSegments(genes);
  const std::size_t segments = segments_;
  if (segments < 2) return false;
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    const std::size_t victim = rng.below(static_cast<std::uint32_t>(segments));
    // Every task of the victim needs another capable agent in the chromosome: one mask test each.
    glocal::CapabilityMask others = 0;
    for (std::size_t s = 0; s < segments; ++s) {
      if (s != victim) others |= agent_capabilities_[seg_agent_[s]];
    }
    const int* victim_tasks = genes.data() + seg_begin_[victim] + 1;
    const int victim_length = seg_length_[victim];
    bool possible = true;
    for (int k = 0; k < victim_length && possible; ++k) possible = glocal::canDo(others, task_capability_[victim_tasks[k]]);
    if (!possible) continue;
    layout_.clear();
    insertions_.clear();
    for (std::size_t s = 0; s < segments; ++s) {
      if (s != victim) addLayout(seg_agent_[s], genes.data() + seg_begin_[s] + 1, seg_length_[s]);
    }
    // Capable remaining agents per capability, in chromosome order (the segment set no longer
    // changes below, so one pass serves every task).
    const std::size_t stride = layout_.size();
    std::fill(capable_count_.begin(), capable_count_.end(), 0);
    for (std::size_t s = 0; s < stride; ++s) {
      const glocal::CapabilityMask caps = agent_capabilities_[layout_[s].agent];
      for (std::size_t c = 0; c < capable_count_.size(); ++c) {
        if (glocal::canDo(caps, static_cast<int>(c))) by_capability_[c * stride + capable_count_[c]++] = static_cast<int>(s);
      }
    }
    for (int k = 0; k < victim_length; ++k) {
      const int task = victim_tasks[k];
      const auto c = static_cast<std::size_t>(task_capability_[task]);
      drawInsertion(by_capability_[c * stride + rng.below(static_cast<std::uint32_t>(capable_count_[c]))], task, rng);
    }
    assemble(genes);
    return true;
  }
  return false;
}

bool Mutator::mutate(Genes& genes, glocal::Rng& rng) {
  const auto first = rng.below(4);
  for (std::uint32_t k = 0; k < 4; ++k) {
    bool done = false;
    switch ((first + k) % 4) {
      case 0: done = taskSwap(genes, rng); break;
      case 1: done = taskInsert(genes, rng); break;
      case 2: done = agentGrow(genes, rng); break;
      default: done = agentShrink(genes, rng); break;
    }
    if (done) return true;
  }
  return false;
}

Genes randomChromosome(const glocal::PlanningProblem& problem, glocal::Rng& rng) {
  const int n = static_cast<int>(problem.tasks.size());
  const int m = static_cast<int>(problem.agents.size());
  std::vector<glocal::Route> routes(m);
  std::vector<int> order(n), capable;
  for (int t = 0; t < n; ++t) order[t] = t;
  for (int i = n - 1; i > 0; --i) std::swap(order[i], order[rng.below(static_cast<std::uint32_t>(i + 1))]);
  for (int t : order) {
    capable.clear();
    for (int a = 0; a < m; ++a) {
      if (glocal::canDo(problem.agents[a].capabilities, problem.tasks[t].capability)) capable.push_back(a);
    }
    routes[capable[rng.below(static_cast<std::uint32_t>(capable.size()))]].push_back(t);
  }
  // Agent genes in random order (their order has no cost, but keeps the population diverse).
  std::vector<int> agents(m);
  for (int a = 0; a < m; ++a) agents[a] = a;
  for (int i = m - 1; i > 0; --i) std::swap(agents[i], agents[rng.below(static_cast<std::uint32_t>(i + 1))]);
  const GeneCodec codec(n);
  Genes genes;
  genes.reserve(n + m);
  for (int a : agents) {
    if (routes[a].empty()) continue;
    genes.push_back(codec.geneOf(a));
    genes.insert(genes.end(), routes[a].begin(), routes[a].end());
  }
  if (genes.empty()) genes.push_back(codec.geneOf(agents[0]));  // no tasks: one idle agent
  return genes;
}

}  // namespace glocal_planner
