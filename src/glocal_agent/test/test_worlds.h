#pragma once
// The world view the agent tests start from: nothing done, nothing allocated, nobody broken, every
// agent at its start, no capability lost.
#include "glocal_agent/agent_core.h"

namespace glocal_test {

inline glocal_agent::WorldView startWorld(const glocal::Mission& m) {
  glocal_agent::WorldView w;
  w.completed.assign(m.tasks.size(), false);
  w.allocated.assign(m.agents.size(), {});
  w.broken.assign(m.agents.size(), false);
  for (const auto& a : m.agents) w.positions.push_back(a.position);
  w.lost.assign(m.agents.size(), 0);
  return w;
}

}  // namespace glocal_test
