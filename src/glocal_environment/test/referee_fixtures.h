#pragma once
// Shared by the Referee tests: a small analytic world (see test_referee.cpp for the arithmetic).
#include <gtest/gtest.h>

#include <optional>
#include <utility>
#include <vector>

#include "glocal_environment/referee.h"

namespace glocal_environment::fixtures {

// v_max 10 m/s, every task duration 0. Capabilities: c = bit 0, d = bit 1.
inline glocal::Mission mission() {
  glocal::Mission m;
  m.name = "referee";
  m.v_max = 10.0;
  m.capabilities = {"c", "d"};
  m.agents = {{"a0", {0, 0}, 0b01}, {"a1", {0, 0}, 0b11}, {"a2", {0, 0}, 0b01}};
  m.tasks = {{"t0", {100, 0}, 0, 0.0}, {"t1", {300, 0}, 0, 0.0}, {"t2", {0, 200}, 1, 0.0}, {"t3", {0, 50}, 0, 0.0}};
  return m;
}

inline glocal::RunConfig config(int failures, double tick_s = 1.0) {
  glocal::RunConfig c;
  c.approach = glocal::Approach::Glocal;
  c.tick_s = tick_s;
  c.replan_model = glocal::ReplanModel::Deterministic;
  c.replan_ticks = 5;
  c.failures = failures;
  c.failure_window_low = 0.5;
  c.failure_window_high = 0.5;
  c.local_repair_ticks = 3;
  return c;
}

inline AgentReport report(int agent, std::uint32_t tick, glocal::Vec2 at, std::vector<int> allocated,
                   std::vector<int> done = {}) {
  AgentReport r;
  r.agent = agent;
  r.tick = tick;
  r.position = at;
  r.allocated = std::move(allocated);
  r.completed_now = std::move(done);
  r.current_task = r.allocated.empty() ? -1 : r.allocated.front();
  return r;
}

// The states every live agent reports, by phase of the test.
// Before any failure: a0 has t0 then t1 (10 s + 20 s = 30 s), a1 has t2 (20 s), a2 is idle.
// m_D = 30 s. Only a0 may fail: a1 is the last agent with d (t2 pending), a2 is not executing.
inline std::vector<AgentReport> before(std::uint32_t t) {
  return {report(0, t, {0, 0}, {0, 1}), report(1, t, {0, 0}, {2}), report(2, t, {0, 0}, {})};
}
// After a0 failed: a1 keeps t2 (20 s), a2 stands at t0's place with t1 left (20 s). m_D = 20 s.
inline std::vector<AgentReport> after(std::uint32_t t) {
  return {report(1, t, {0, 0}, {2}), report(2, t, {100, 0}, {1})};
}

inline TickOutcome close(Referee& r, std::vector<AgentReport> reports) {
  for (auto& rep : reports) EXPECT_TRUE(r.acceptReport(rep)) << "agent " << rep.agent << " tick " << rep.tick;
  EXPECT_TRUE(r.tickReady());
  return r.closeTick();
}

// `reports` without the one of `agent` (it died or hung).
inline std::vector<AgentReport> without(std::vector<AgentReport> reports, int agent) {
  std::vector<AgentReport> out;
  for (auto& r : reports) {
    if (r.agent != agent) out.push_back(std::move(r));
  }
  return out;
}

// Closes ticks from..to (inclusive) with `states`; returns the first failure injected, if any.
inline std::optional<std::pair<std::uint32_t, int>> run(Referee& r, std::uint32_t from, std::uint32_t to,
                                                 std::vector<AgentReport> (*states)(std::uint32_t)) {
  for (std::uint32_t t = from; t <= to; ++t) {
    const TickOutcome out = close(r, states(t));
    if (out.failed_agent) return std::make_pair(t, *out.failed_agent);
  }
  return std::nullopt;
}


}  // namespace glocal_environment::fixtures
