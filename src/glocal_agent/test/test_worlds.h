#pragma once
// The world view the agent tests start from: nothing done, nothing allocated, nobody broken, every
// agent at its start, no capability lost.
#include <string>
#include <utility>
#include <vector>

#include "glocal_agent/agent_core.h"

namespace glocal_test {

// One robot "a" (capability c) at the origin, v_max 10 m/s; t0 at (25, 0) takes 3 s on site, t1 at
// (35, 0) none, t2 at (0, 40) 1 s.
inline glocal::Mission oneRobotLine(const std::string& name) {
  glocal::Mission m;
  m.name = name;
  m.v_max = 10.0;
  m.capabilities = {"c"};
  m.agents = {{"a", {0, 0}, 1}};
  m.tasks = {{"t0", {25, 0}, 0, 3.0}, {"t1", {35, 0}, 0, 0.0}, {"t2", {0, 40}, 0, 1.0}};
  return m;
}

// Three agents on the x axis, v_max 10 m/s, durations 0: a0 (c) at 0, a1 (c) at 100, a2 (d) at
// 200; t0 (c) at 10, t1 (c) at 90, t2 (c) at 150, t3 (d) at 210.
inline glocal::Mission lineMission(const std::string& name) {
  glocal::Mission m;
  m.name = name;
  m.v_max = 10.0;
  m.capabilities = {"c", "d"};
  m.agents = {{"a0", {0, 0}, 0b01}, {"a1", {100, 0}, 0b01}, {"a2", {200, 0}, 0b10}};
  m.tasks = {{"t0", {10, 0}, 0, 0.0}, {"t1", {90, 0}, 0, 0.0}, {"t2", {150, 0}, 0, 0.0}, {"t3", {210, 0}, 1, 0.0}};
  return m;
}

// On the x axis, v_max 10 m/s, durations 0. c = bit 0, d = bit 1. a0 (c) at 0, a1 (c) at 1000,
// a2 (c, d) at 500; t0 (c) at 100, t1 (c) at 600, t2 (c) at 900, t3 (d) at (500, 100).
inline glocal::Mission researchLine(const std::string& name) {
  glocal::Mission m;
  m.name = name;
  m.v_max = 10.0;
  m.capabilities = {"c", "d"};
  m.agents = {{"a0", {0, 0}, 0b01}, {"a1", {1000, 0}, 0b01}, {"a2", {500, 0}, 0b11}};
  m.tasks = {{"t0", {100, 0}, 0, 0.0}, {"t1", {600, 0}, 0, 0.0}, {"t2", {900, 0}, 0, 0.0}, {"t3", {500, 100}, 1, 0.0}};
  return m;
}

inline glocal_agent::WorldView startWorld(const glocal::Mission& m) {
  glocal_agent::WorldView w;
  w.completed.assign(m.tasks.size(), false);
  w.allocated.assign(m.agents.size(), {});
  w.broken.assign(m.agents.size(), false);
  for (const auto& a : m.agents) w.positions.push_back(a.position);
  w.lost.assign(m.agents.size(), 0);
  return w;
}

// startWorld with each agent's allocation.
inline glocal_agent::WorldView allocatedWorld(const glocal::Mission& m, std::vector<std::vector<int>> allocated) {
  glocal_agent::WorldView w = startWorld(m);
  w.allocated = std::move(allocated);
  return w;
}

}  // namespace glocal_test
