#include "glocal_planner/evaluator.h"

#include <algorithm>

namespace glocal_planner {

Evaluator::Evaluator(const glocal::PlanningProblem& problem)
    : problem_(problem),
      table_(problem),
      codec_(static_cast<int>(problem.tasks.size())),
      nodes_(problem.tasks.size() + problem.agents.size()),
      fast_(table_.uniformSpeed()),
      has_end_(problem.return_to_start || !problem.depots.empty()),
      paper_(problem.isPaperProblem()) {
  const std::size_t n = problem.tasks.size();
  const std::size_t m = problem.agents.size();
  // Rows: tasks 0..n-1, then agent starts n..n+m-1 (the nodes a leg can start from). Columns: one
  // per gene; an agent gene's column holds that agent's ready time (see timeRoutes).
  leg_.resize(nodes_ * nodes_);
  home_leg_.resize(nodes_ * m);
  keep_.resize(nodes_);
  for (std::size_t from = 0; from < nodes_; ++from) {
    const int node = from < n ? static_cast<int>(from) : table_.startNode(static_cast<int>(from - n));
    for (std::size_t t = 0; t < n; ++t) leg_[from * nodes_ + t] = table_.time(node, static_cast<int>(t)) + problem.tasks[t].duration_s;
    for (std::size_t a = 0; a < m; ++a) leg_[from * nodes_ + n + a] = problem.agents[a].ready_time_s;
    for (std::size_t a = 0; a < m; ++a) home_leg_[from * m + a] = table_.endTime(static_cast<int>(a), node);
    keep_[from] = from < n ? 1.0 : 0.0;
  }
  prefix_.resize(nodes_);
  for (std::size_t a = 0; a < m; ++a) {
    empty_time_.push_back(glocal::routeTime(problem, table_, static_cast<int>(a), nullptr, 0));
    idle_floor_ = std::max(idle_floor_, empty_time_.back());
  }
}

double Evaluator::objective(const Genes& genes) const {
  if (!fast_ || !paper_) {
    std::vector<double> times(problem_.agents.size());
    return timeRoutes(genes, agentGenePositions(problem_, genes), times.data());
  }
  const bool closed = has_end_;
  const std::size_t n = problem_.tasks.size();
  const std::size_t m = problem_.agents.size();
  const double* leg = leg_.data();
  double worst = idle_floor_;
  double time = 0.0;
  int agent = -1;
  std::size_t at = 0;  // row of leg_: a task, or n + agent for its start
  for (int g : genes) {
    if (codec_.isAgent(g)) {
      if (agent >= 0) {
        if (closed) time += home_leg_[at * m + agent];
        worst = std::max(worst, time);
      }
      agent = codec_.agentOf(g);
      time = problem_.agents[agent].ready_time_s;
      at = n + static_cast<std::size_t>(agent);
    } else {
      time += leg[at * nodes_ + static_cast<std::size_t>(g)];
      at = static_cast<std::size_t>(g);
    }
  }
  if (agent >= 0) {
    if (closed) time += home_leg_[at * m + agent];
    worst = std::max(worst, time);
  }
  return worst;
}

double Evaluator::routeTime(const Genes& genes, int begin, int end) const {
  const std::size_t m = problem_.agents.size();
  const int agent = codec_.agentOf(genes[begin]);
  if (!fast_) return glocal::routeTime(problem_, table_, agent, genes.data() + begin + 1, static_cast<std::size_t>(end - begin - 1));
  const double* leg = leg_.data();
  double time = problem_.agents[agent].ready_time_s;
  auto at = static_cast<std::size_t>(genes[begin]);  // an agent gene's row is its start
  for (int i = begin + 1; i < end; ++i) {
    time += leg[at * nodes_ + static_cast<std::size_t>(genes[i])];
    at = static_cast<std::size_t>(genes[i]);
  }
  if (has_end_) time += home_leg_[at * m + agent];
  return time;
}

double Evaluator::combine(const double* times) const {
  double worst = idle_floor_, sum = 0.0;
  for (std::size_t a = 0; a < problem_.agents.size(); ++a) {
    worst = std::max(worst, times[a]);
    sum += times[a];
  }
  return glocal::objectiveOf(problem_, worst, sum);
}

double Evaluator::timeRoutesOneByOne(const Genes& genes, const Starts& starts, double* times) const {
  std::copy(empty_time_.begin(), empty_time_.end(), times);
  for (int s = 0; s < static_cast<int>(starts.size()); ++s) {
    times[codec_.agentOf(genes[starts[s]])] = routeTime(genes, starts[s], segmentEnd(genes, starts, s));
  }
  return combine(times);
}

namespace {
// Where each of `Chains` chains starts: the agent gene nearest to c / Chains of the way (routes
// are not split); boundary[Chains] = size.
template <int Chains>
void chainBoundaries(const int* starts, int count, int size, int* boundary) {
  boundary[0] = 0;
  boundary[Chains] = size;
  int segment = 0;
  for (int c = 1; c < Chains; ++c) {
    const int target = size * c / Chains;
    while (segment + 1 < count && starts[segment + 1] <= target) ++segment;
    int best = std::max(starts[segment], boundary[c - 1]);
    if (segment + 1 < count && starts[segment + 1] - target < target - best) best = starts[segment + 1];
    boundary[c] = best;
  }
}
}  // namespace

double Evaluator::timeRoutes(const Genes& genes, const Starts& starts_vector, double* times) const {
  // A route's time is a chain of dependent additions; routes are independent of one another.
  // Four chains, each a run of whole routes of about a quarter of the genes, advance in lockstep
  // so their additions overlap in the pipeline. Each gene is one branch-free step (see keep_):
  //   x = x * keep[g] + leg[previous node][g]
  // resets x to the ready time on an agent gene and adds the leg on a task gene, with the same
  // additions in the same order as the branching loop of makespan(), so the results are
  // bit-identical. x after every gene goes to prefix_; a route's time is x at its last gene.
  constexpr int kChains = 4;
  const int* starts = starts_vector.data();
  const int count = static_cast<int>(starts_vector.size());
  const std::size_t m = problem_.agents.size();
  if (count == 0) {
    std::copy(empty_time_.begin(), empty_time_.end(), times);
    return combine(times);
  }
  if (!fast_) return timeRoutesOneByOne(genes, starts_vector, times);
  const int size = static_cast<int>(genes.size());
  const int* gene = genes.data();
  const double* keep = keep_.data();
  const double* leg = leg_.data();
  double* prefix = prefix_.data();
  int boundary[kChains + 1];
  chainBoundaries<kChains>(starts, count, size, boundary);
  double x[kChains] = {0.0, 0.0, 0.0, 0.0};
  const double* row[kChains] = {leg, leg, leg, leg};
  int pos[kChains], end[kChains];
  int common = size;
  for (int c = 0; c < kChains; ++c) {
    pos[c] = boundary[c];
    end[c] = boundary[c + 1];
    common = std::min(common, end[c] - pos[c]);
  }
  auto step = [&](int c) {
    const int g = gene[pos[c]];
    x[c] = x[c] * keep[g] + row[c][g];
    row[c] = leg + static_cast<std::size_t>(g) * nodes_;
    prefix[pos[c]++] = x[c];
  };
  for (int k = 0; k < common; ++k) {
    step(0);
    step(1);
    step(2);
    step(3);
  }
  for (int c = 0; c < kChains; ++c) {
    while (pos[c] < end[c]) step(c);
  }
  std::copy(empty_time_.begin(), empty_time_.end(), times);
  for (int s = 0; s < count; ++s) {
    const int last = (s + 1 < count ? starts[s + 1] : size) - 1;  // the route's last gene
    const auto agent = static_cast<std::size_t>(codec_.agentOf(gene[starts[s]]));
    times[agent] = prefix[last];
    if (has_end_) times[agent] += home_leg_[static_cast<std::size_t>(gene[last]) * m + agent];
  }
  return combine(times);
}

double Evaluator::retime(const Genes& genes, const Starts& starts, double* times, const Change& change) const {
  if (change.all) return timeRoutes(genes, starts, times);
  for (int k = 0; k < change.count; ++k) {
    const auto s = static_cast<std::size_t>(change.segments[k]);
    times[codec_.agentOf(genes[starts[s]])] = routeTime(genes, starts[s], segmentEnd(genes, starts, s));
  }
  return combine(times);
}

}  // namespace glocal_planner
