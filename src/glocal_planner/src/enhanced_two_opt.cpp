// Route improvement of mode enhanced: 2-opt with neighbour lists and don't-look bits
// (enhanced_search.h). Only the tasks whose edges changed are looked at, and from a task only
// the moves that give it an edge to a nearer task than the one it loses (the classic gain
// criterion: every improving 2-opt move has such an endpoint), so a move costs what it changed,
// not the square of the route's length.
#include <algorithm>

#include "glocal_planner/enhanced_search.h"

namespace glocal_planner {

using glocal::Route;

void EnhancedSearch::place(int a, const Route& r, std::size_t from, std::size_t to) {
  to = std::min(to, r.size());
  for (std::size_t k = from; k < to; ++k) {
    pos_[r[k]] = static_cast<int>(k);
    route_of_[r[k]] = a;
  }
}

void EnhancedSearch::markAround(const Route& r, std::size_t k) {
  if (k > 0) marked_[r[k - 1]] = 1;
  if (k < r.size()) marked_[r[k]] = 1;
  if (k + 1 < r.size()) marked_[r[k + 1]] = 1;
}

int EnhancedSearch::twoOpt(int a, Route& r) {
  int moves = 0;
  queue_.clear();
  linked_route_ = false;
  for (int t : r) {
    if (marked_[t]) queue_.push_back(t);
  }
  if (has_links_) {
    for (int t : r) linked_route_ = linked_route_ || !relatives_[t].empty();
  }
  while (!queue_.empty()) {
    const int x = queue_.back();
    queue_.pop_back();
    marked_[x] = 0;
    moves += tryTwoOpt(a, r, x, true) || tryTwoOpt(a, r, x, false) || tryEndReversal(a, r, x);
  }
  return moves;
}

// One improving move that replaces x's edge to its successor (forward) or predecessor with an
// edge to a nearer task y, and y's edge on the same side with one between the two old
// neighbours; applies the first one found and marks its four endpoints.
bool EnhancedSearch::tryTwoOpt(int a, Route& r, int x, bool forward) {
  const int len = static_cast<int>(r.size());
  const auto at = [&](int k) { return k < 0 ? kStart : (k >= len ? kEnd : r[k]); };
  const int i = pos_[x];
  const int x_next = at(forward ? i + 1 : i - 1);
  const double lost = edge(a, x, x_next);
  for (int y : near_[x]) {
    if (y == x || route_of_[y] != a) continue;
    const double gain = lost - edge(a, x, y);
    if (gain <= kEps) break;  // every farther y gains less
    const int j = pos_[y];
    const int y_next = at(forward ? j + 1 : j - 1);
    if (y == x_next || y_next == x) continue;
    if (edge(a, x_next, y_next) - edge(a, y, y_next) - gain >= -kEps) continue;
    const int lo = forward ? std::min(i, j) + 1 : std::min(i, j);
    const int hi = forward ? std::max(i, j) : std::max(i, j) - 1;
    if (!reversible(r, lo, hi)) continue;
    std::reverse(r.begin() + lo, r.begin() + hi + 1);
    place(a, r, lo, hi + 1);
    for (int t : {x, x_next, y, y_next}) requeue(t);
    return true;
  }
  return false;
}

// The two moves that join x to the route's start or end, which no neighbour list holds:
// reversing r[i ..] (x then goes last, before the end) or r[.. i] (x goes first, after the start).
bool EnhancedSearch::tryEndReversal(int a, Route& r, int x) {
  const int len = static_cast<int>(r.size());
  const int i = pos_[x];
  if (i + 1 < len) {
    const int before = i > 0 ? r[i - 1] : kStart, last = r[len - 1];
    const double saving = edge(a, before, x) + edge(a, last, kEnd) - edge(a, before, last) - edge(a, x, kEnd);
    if (saving > kEps && reversible(r, i, len - 1)) {
      std::reverse(r.begin() + i, r.end());
      place(a, r, i);
      for (int t : {before, x, last}) requeue(t);
      return true;
    }
  }
  if (i > 0) {
    const int first = r[0], after = i + 1 < len ? r[i + 1] : kEnd;
    const double saving = edge(a, kStart, first) + edge(a, x, after) - edge(a, kStart, x) - edge(a, first, after);
    if (saving > kEps && reversible(r, 0, i)) {
      std::reverse(r.begin(), r.begin() + i + 1);
      place(a, r, 0, i + 1);
      for (int t : {first, x, after}) requeue(t);
      return true;
    }
  }
  return false;
}

void EnhancedSearch::requeue(int t) {
  if (t >= 0 && !marked_[t]) {
    marked_[t] = 1;
    queue_.push_back(t);
  }
}

// Whether r[lo .. hi] holds no two linked tasks (reversing it would swap their order).
bool EnhancedSearch::reversible(const Route& r, int lo, int hi) {
  if (!linked_route_) return true;
  bool ok = true;
  for (int k = lo; k <= hi && ok; ++k) {
    for (int x : relatives_[r[k]]) ok = ok && !in_segment_[x];
    in_segment_[r[k]] = 1;
  }
  for (int k = lo; k <= hi; ++k) in_segment_[r[k]] = 0;
  return ok;
}

}  // namespace glocal_planner
