#pragma once
// Small analytic worlds shared by the core tests.
#include "glocal_core/mission.h"

namespace glocal_test {

// Two capabilities, two agents at the origin and at (100, 0), three tasks on the x axis.
//   agent_a: {camera}        at (0, 0)
//   agent_b: {camera, sonar} at (100, 0)
//   t0 camera (10, 0) 5 s;  t1 camera (20, 0) 0 s;  t2 sonar (100, 50) 10 s;  v_max 10 m/s
inline glocal::Mission lineWorld(bool return_to_start = false) {
  glocal::Mission m;
  m.name = "line";
  m.v_max = 10.0;
  m.return_to_start = return_to_start;
  m.capabilities = {"camera", "sonar"};
  m.agents = {{"agent_a", {0, 0}, 0b01}, {"agent_b", {100, 0}, 0b11}};
  m.tasks = {{"t0", {10, 0}, 0, 5.0}, {"t1", {20, 0}, 0, 0.0}, {"t2", {100, 50}, 1, 10.0}};
  return m;
}

}  // namespace glocal_test
