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
  used_.resize(problem.agents.size());
  by_capability_.resize(capabilities);
}

int Mutator::ownerAt(const Genes& genes, std::size_t position) const {
  for (std::size_t i = position + 1; i-- > 0;) {
    if (codec_.isAgent(genes[i])) return codec_.agentOf(genes[i]);
  }
  return -1;
}

bool Mutator::taskSwap(Genes& genes, glocal::Rng& rng) const {
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    const int i = randomTaskPosition(genes, codec_, rng);
    const int j = randomTaskPosition(genes, codec_, rng);
    if (i < 0 || j < 0 || i == j) continue;
    const int owner_i = ownerAt(genes, i);
    const int owner_j = ownerAt(genes, j);
    if (owner_i == owner_j || (capable(owner_i, genes[j]) && capable(owner_j, genes[i]))) {
      std::swap(genes[i], genes[j]);
      return true;
    }
  }
  return false;
}

bool Mutator::taskInsert(Genes& genes, glocal::Rng& rng) const {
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
    if (to > from) std::rotate(genes.begin() + from, genes.begin() + from + 1, genes.begin() + to + 1);
    else std::rotate(genes.begin() + to, genes.begin() + from, genes.begin() + from + 1);
    return true;
  }
  return false;
}

void Mutator::toSegments(const Genes& genes) {
  // Recycle the task lists of the previous call: the steady state allocates nothing.
  for (Segment& seg : segments_) spare_.push_back(std::move(seg.tasks));
  segments_.clear();
  const std::size_t size = genes.size();
  std::size_t i = 0;
  while (i < size) {
    Segment seg;
    seg.agent = codec_.agentOf(genes[i]);
    std::size_t end = i + 1;
    while (end < size && !codec_.isAgent(genes[end])) ++end;
    if (!spare_.empty()) {
      seg.tasks = std::move(spare_.back());
      spare_.pop_back();
    }
    seg.tasks.assign(genes.begin() + i + 1, genes.begin() + end);  // one bulk copy per agent
    segments_.push_back(std::move(seg));
    i = end;
  }
}

void Mutator::fromSegments(Genes& genes) const {
  genes.clear();
  for (const Segment& s : segments_) {
    genes.push_back(codec_.geneOf(s.agent));
    genes.insert(genes.end(), s.tasks.begin(), s.tasks.end());
  }
}

void Mutator::insertRandomly(std::size_t segment, int task, glocal::Rng& rng) {
  auto& tasks = segments_[segment].tasks;
  const auto at = rng.below(static_cast<std::uint32_t>(tasks.size() + 1));
  tasks.insert(tasks.begin() + at, task);
}

bool Mutator::agentGrow(Genes& genes, glocal::Rng& rng) {
  std::fill(used_.begin(), used_.end(), 0);
  for (int g : genes) {
    if (codec_.isAgent(g)) used_[codec_.agentOf(g)] = 1;
  }
  scratch_.clear();
  for (std::size_t a = 0; a < used_.size(); ++a) {
    if (!used_[a]) scratch_.push_back(static_cast<int>(a));
  }
  if (scratch_.empty()) return false;
  const int agent = scratch_[rng.below(static_cast<std::uint32_t>(scratch_.size()))];
  // Insertion point in [1, size]: the new agent gene goes before genes[at].
  const auto at = 1 + rng.below(static_cast<std::uint32_t>(genes.size()));
  toSegments(genes);
  // Locate the segment and offset that `at` falls into.
  std::size_t position = 0, segment = 0, offset = 0;
  for (segment = 0; segment < segments_.size(); ++segment) {
    const std::size_t length = 1 + segments_[segment].tasks.size();
    if (at <= position + length) {
      offset = at - position - 1;
      break;
    }
    position += length;
  }
  Segment grown;
  grown.agent = agent;
  auto& donor = segments_[segment].tasks;
  grown.tasks.assign(donor.begin() + offset, donor.end());
  donor.resize(offset);
  // Tasks the new agent cannot do go to random capable agents already in the chromosome (the
  // donor is capable, so there is always at least one).
  scratch_.clear();
  auto keep = std::stable_partition(grown.tasks.begin(), grown.tasks.end(),
                                    [&](int t) { return capable(agent, t); });
  scratch_.assign(keep, grown.tasks.end());
  grown.tasks.erase(keep, grown.tasks.end());
  segments_.insert(segments_.begin() + segment + 1, std::move(grown));
  std::vector<std::size_t>& candidates = candidates_;
  for (int task : scratch_) {
    candidates.clear();
    for (std::size_t s = 0; s < segments_.size(); ++s) {
      if (segments_[s].agent != agent && capable(segments_[s].agent, task)) candidates.push_back(s);
    }
    insertRandomly(candidates[rng.below(static_cast<std::uint32_t>(candidates.size()))], task, rng);
  }
  fromSegments(genes);
  return true;
}

bool Mutator::agentShrink(Genes& genes, glocal::Rng& rng) {
  toSegments(genes);
  if (segments_.size() < 2) return false;
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    const std::size_t victim = rng.below(static_cast<std::uint32_t>(segments_.size()));
    // Every task of the victim needs another capable agent in the chromosome: one mask test each.
    glocal::CapabilityMask others = 0;
    for (std::size_t s = 0; s < segments_.size(); ++s) {
      if (s != victim) others |= agent_capabilities_[segments_[s].agent];
    }
    bool possible = true;
    for (int task : segments_[victim].tasks) {
      if (!glocal::canDo(others, task_capability_[task])) {
        possible = false;
        break;
      }
    }
    if (!possible) continue;
    scratch_ = segments_[victim].tasks;
    spare_.push_back(std::move(segments_[victim].tasks));
    segments_.erase(segments_.begin() + victim);
    // Capable remaining agents per capability, in chromosome order (the segment set no longer
    // changes below, so one pass serves every task).
    for (auto& list : by_capability_) list.clear();
    for (std::size_t seg = 0; seg < segments_.size(); ++seg) {
      const glocal::CapabilityMask caps = agent_capabilities_[segments_[seg].agent];
      for (std::size_t c = 0; c < by_capability_.size(); ++c) {
        if (glocal::canDo(caps, static_cast<int>(c))) by_capability_[c].push_back(seg);
      }
    }
    for (int task : scratch_) {
      const auto& candidates = by_capability_[task_capability_[task]];
      insertRandomly(candidates[rng.below(static_cast<std::uint32_t>(candidates.size()))], task, rng);
    }
    fromSegments(genes);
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
