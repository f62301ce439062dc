#pragma once
// How a global re-plan is charged in ticks (docs/design.md "Time model") — the one rule the
// planner, the environment, the agents and the simulator share.
//   deterministic: the plan requested at tick r takes effect at tick r + ticks; nobody runs that
//                  tick before the plan is there, so the same seed gives the same run.
//   realtime:      the plan takes effect when it arrives; wall time spent planning becomes ticks
//                  through the clock's rate cap.
#include <cstdint>

#include "glocal_core/run_config.h"

namespace glocal {

struct ReplanTiming {
  bool deterministic = true;
  std::uint32_t ticks = 5;  // ticks per planner call (deterministic model), >= 2

  static ReplanTiming of(const RunConfig& c) {
    return ReplanTiming{c.replan_model == ReplanModel::Deterministic, static_cast<std::uint32_t>(c.replan_ticks)};
  }
  // The plan's effective tick as the planner stamps it; 0 = on arrival.
  std::uint32_t effectiveTick(std::uint32_t requested) const { return deterministic ? requested + ticks : 0; }
  // Tick `t` must wait for the plan requested at `requested` (deterministic model only).
  bool mustWaitForPlan(std::uint32_t t, std::uint32_t requested) const {
    return deterministic && t >= requested + ticks;
  }
};

}  // namespace glocal
