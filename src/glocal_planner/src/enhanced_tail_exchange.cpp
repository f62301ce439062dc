// Inter-route improvement of mode enhanced (enhanced_search.h): 2-opt* between the longest route
// and another one. The ruin-and-recreate moves change a few tasks at a time; the partition of a
// min-max plan often needs a whole stretch moved across, which this move does in one step: the
// longest route a and a route b exchange their tails (a = a's head + b's tail, b = b's head + a's
// tail), or their heads, reversed (a = a's head + b's head reversed, b = a's tail reversed + b's
// tail). Every candidate gives a task x of a an edge to one of its nearest tasks y, and is priced
// in O(1) from the prefix sums along_ and work_ (travel is symmetric, so a reversed stretch costs
// what it did).
#include <algorithm>

#include "glocal_planner/enhanced_search.h"

namespace glocal_planner {

namespace {
constexpr int kNearTasks = 16;  // the nearest tasks of x tried as its new neighbour
}  // namespace

using glocal::Route;

void EnhancedSearch::measure(const Route& r) {
  double along = 0, work = 0;
  for (std::size_t k = 0; k < r.size(); ++k) {
    if (k > 0) along += table_.time(r[k - 1], r[k]);
    work += p_.tasks[r[k]].duration_s;
    along_[r[k]] = along;
    work_[r[k]] = work;
  }
}

double EnhancedSearch::piecesTime(const State& s, int c, const Piece& first, const Piece& second) const {
  double time = p_.agents[c].ready_time_s;
  int at = kStart;
  const double slowness = table_.slowness(c);
  for (const Piece* q : {&first, &second}) {
    if (q->lo > q->hi) continue;
    const Route& r = s.routes[q->agent];
    const int lo = r[q->lo], hi = r[q->hi];
    time += edge(c, at, q->reversed ? hi : lo) + slowness * (along_[hi] - along_[lo]) + work_[hi] - work_[lo] +
            p_.tasks[lo].duration_s;
    at = q->reversed ? lo : hi;
  }
  return time + edge(c, at, kEnd);
}

// Whether agent c may take every task of the piece: tasks without pairs (a pair split across two
// agents, or reversed, would break) that c can do and that are pinned to no other agent.
bool EnhancedSearch::movable(const State& s, const Piece& piece, int c) const {
  if (piece.agent == c) return true;
  const Route& r = s.routes[piece.agent];
  for (int k = piece.lo; k <= piece.hi; ++k) {
    const int t = r[k];
    if (!relatives_[t].empty() || !canTake(c, groups_.group_of[t])) return false;
  }
  return true;
}

int EnhancedSearch::exchangeTails(State& s) {
  for (int a = 0; a < m_; ++a) {
    place(a, s.routes[a]);
    measure(s.routes[a]);
  }
  int applied = 0;
  // Each one lowers the objective by more than kEps, or the total at an objective no higher; the
  // cap bounds what float rounding between the price and the exact re-timing could add.
  while (applied < n_ && exchangeOnce(s)) ++applied;
  return applied;
}

// The first improving exchange between the longest route and another, applied.
bool EnhancedSearch::exchangeOnce(State& s) {
  std::fill(std::begin(top_), std::end(top_), -1);
  for (int a = 0; a < m_; ++a) {
    int k = 3;
    while (k > 0 && (top_[k - 1] < 0 || s.times[a] > s.times[top_[k - 1]])) --k;
    if (k == 3) continue;
    for (int i = 2; i > k; --i) top_[i] = top_[i - 1];
    top_[k] = a;
  }
  return exchangeNear(s, top_[0]) || exchangeWhole(s, top_[0]);
}

// The exchanges that give a task x of route a an edge to one of its nearest tasks y.
bool EnhancedSearch::exchangeNear(State& s, int a) {
  const int len = static_cast<int>(s.routes[a].size());
  for (int i = 0; i < len; ++i) {
    const int x = s.routes[a][i];
    int seen = 0;
    for (int y : near_[x]) {
      if (seen >= kNearTasks) break;
      if (y == x) continue;
      ++seen;
      const int b = route_of_[y];
      if (b < 0 || b == a) continue;
      const int j = pos_[y];
      // x -> y as: a's head to b's tail; b's head to a's tail (y -> x); heads reversed (x -> y,
      // and x's successor after y's successor); and tails reversed through (x's predecessor, y's).
      if (tryExchange(s, a, i, b, j - 1, false) || tryExchange(s, a, i - 1, b, j, false) ||
          tryExchange(s, a, i, b, j, true) || tryExchange(s, a, i - 1, b, j - 1, true)) {
        return true;
      }
    }
  }
  return false;
}

// The exchanges no neighbour list reaches: route a and another one swapped between their agents
// (as they are, or both reversed), a's tail (or a's tail reversed) handed to an agent without
// tasks, and, when a has none (the longest only by its ready time and end leg), another route's
// tail or head (reversed) handed to a. They matter when agents differ (start, speed, capabilities,
// depots, ready times).
bool EnhancedSearch::exchangeWhole(State& s, int a) {
  const int len = static_cast<int>(s.routes[a].size());
  for (int b = 0; b < m_; ++b) {
    if (b == a) continue;
    const int lb = static_cast<int>(s.routes[b].size());
    if (len == 0) {
      for (int ib = -1; ib < lb; ++ib) {
        if (tryExchange(s, a, -1, b, ib, false) || tryExchange(s, a, -1, b, ib, true)) return true;
      }
    } else if (lb == 0) {
      for (int ia = -1; ia + 1 < len; ++ia) {
        if (tryExchange(s, a, ia, b, -1, false) || tryExchange(s, a, ia, b, -1, true)) return true;
      }
    } else if (tryExchange(s, a, -1, b, -1, false) || tryExchange(s, a, -1, b, lb - 1, true)) {
      return true;
    }
  }
  return false;
}

// New a: a[0 .. ia] then b[ib+1 ..] (or b[ib .. 0] when reversed); new b: b[0 .. ib] then
// a[ia+1 ..] (or a[.. ia+1] reversed, then b[ib+1 ..]). Applied when it lowers (objective, total).
bool EnhancedSearch::tryExchange(State& s, int a, int ia, int b, int ib, bool reversed) {
  const int la = static_cast<int>(s.routes[a].size()), lb = static_cast<int>(s.routes[b].size());
  const Piece head_a{a, 0, ia, false}, tail_a{a, ia + 1, la - 1, reversed};
  const Piece head_b{b, 0, ib, reversed}, tail_b{b, ib + 1, lb - 1, false};
  const Piece& to_a = reversed ? head_b : tail_b;
  const double ta = piecesTime(s, a, head_a, to_a);
  const double tb = reversed ? piecesTime(s, b, tail_a, tail_b) : piecesTime(s, b, head_b, tail_a);
  double others = 0;
  for (int k : top_) {
    if (k >= 0 && k != a && k != b) {
      others = s.times[k];
      break;
    }
  }
  const double total = s.total - s.times[a] - s.times[b] + ta + tb;
  const double objective = glocal::objectiveOf(p_, std::max({others, ta, tb}), total);
  // A tie must not raise the objective at all: with a tolerance both ways, three exchanges could
  // form a cycle (each within it, the totals going round).
  if (!(objective < s.objective - kEps || (objective <= s.objective && total < s.total - kEps))) return false;
  if (!movable(s, to_a, a) || !movable(s, tail_a, b)) return false;
  const Route& ra = s.routes[a];
  const Route& rb = s.routes[b];
  Route new_a(ra.begin(), ra.begin() + (ia + 1)), new_b;
  if (reversed) {
    new_a.insert(new_a.end(), rb.rend() - (ib + 1), rb.rend());
    new_b.assign(ra.rbegin(), ra.rend() - (ia + 1));
  } else {
    new_a.insert(new_a.end(), rb.begin() + (ib + 1), rb.end());
    new_b.assign(rb.begin(), rb.begin() + (ib + 1));
  }
  new_b.insert(new_b.end(), reversed ? rb.begin() + (ib + 1) : ra.begin() + (ia + 1), reversed ? rb.end() : ra.end());
  s.routes[a] = std::move(new_a);
  s.routes[b] = std::move(new_b);
  std::fill(touched_.begin(), touched_.end(), 0);
  for (int c : {a, b}) place(c, s.routes[c]);  // both first: the 2-opt reads route_of_
  for (int c : {a, b}) {
    Route& r = s.routes[c];
    for (int t : r) marked_[t] = 1;  // a stretch came from another route: look from every task
    twoOpt(c, r);
    measure(r);
    touched_[c] = 1;
  }
  retime(s, &touched_);
  return true;
}

}  // namespace glocal_planner
