#pragma once
// Seeded generator of the paper's benchmark missions (section VII): m agents with random
// capability sets, n tasks each needing one capability, on a square area. Every capability is
// held by at least `failure_margin + 1` agents, so the mission stays feasible after any
// `failure_margin` agent failures. On a map, the points lie on free cells of one region.
#include <cstdint>
#include <memory>
#include <string>

#include "glocal_core/mission.h"

namespace glocal {

struct InstanceSpec {
  std::string name = "problem";
  int agents = 10;
  int tasks = 50;
  int capabilities = 4;
  int failure_margin = 3;        // failures the mission must survive
  double area_m = 1000.0;        // side of the square area [m]
  double min_duration_s = 5.0;   // [s]
  double max_duration_s = 60.0;  // [s]
  double v_max = 10.0;           // [m/s]
  bool return_to_start = false;
  std::uint64_t seed = 1;
  // On a grid map: agents and tasks on random free cells (their centres) of its largest free
  // region, so every task can be reached; `area_m` is then unused. Null: the square area.
  std::shared_ptr<const GridTravel> map{};
};

// Throws std::invalid_argument naming the field on an impossible spec.
Mission generateInstance(const InstanceSpec& spec);

}  // namespace glocal
