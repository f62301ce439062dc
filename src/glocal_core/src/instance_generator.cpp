#include "glocal_core/instance_generator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "glocal_core/grid_travel.h"
#include "glocal_core/mission_validation.h"
#include "glocal_core/rng.h"

namespace glocal {

namespace {
const char* kCapabilityNames[] = {"camera", "gripper", "sonar", "lidar", "thermal", "sampler", "manipulator", "radio"};

void require(bool ok, const std::string& field, const std::string& why) {
  if (!ok) throw std::invalid_argument("instance spec: " + field + ": " + why);
}

double round2(double v) { return std::round(v * 100.0) / 100.0; }

// The free cells of the map's largest region (the first such region on a tie), in index order.
std::vector<GridCell> largestRegion(const GridTravel& travel) {
  const GridMap& map = travel.map();
  std::vector<int> size;
  std::vector<GridCell> free;
  for (int row = 0; row < map.height; ++row) {
    for (int col = 0; col < map.width; ++col) {
      const int r = travel.region(map.centreOf({col, row}));
      if (r < 0) continue;
      if (static_cast<std::size_t>(r) >= size.size()) size.resize(static_cast<std::size_t>(r) + 1, 0);
      ++size[static_cast<std::size_t>(r)];
      free.push_back({col, row});
    }
  }
  require(!free.empty(), "map", "has no free cell");
  const int largest = static_cast<int>(std::max_element(size.begin(), size.end()) - size.begin());
  free.erase(std::remove_if(free.begin(), free.end(),
                            [&](const GridCell& c) { return travel.region(map.centreOf(c)) != largest; }),
             free.end());
  return free;
}
// Every capability on at least `holders_needed` agents: random agents without it get it.
void addHolders(Mission& m, int holders_needed, Rng& rng) {
  for (int c = 0; c < static_cast<int>(m.capabilities.size()); ++c) {
    std::vector<int> without;
    int holders = 0;
    for (int a = 0; a < static_cast<int>(m.agents.size()); ++a) {
      if (canDo(m.agents[a].capabilities, c))
        ++holders;
      else
        without.push_back(a);
    }
    while (holders < holders_needed) {
      const auto pick = rng.below(static_cast<std::uint32_t>(without.size()));
      m.agents[without[pick]].capabilities |= CapabilityMask{1} << c;
      without.erase(without.begin() + pick);
      ++holders;
    }
  }
}
}  // namespace

Mission generateInstance(const InstanceSpec& spec) {
  require(spec.agents >= 1, "agents", "must be >= 1");
  require(spec.tasks >= 1, "tasks", "must be >= 1");
  require(spec.capabilities >= 1 && spec.capabilities <= static_cast<int>(kMaxCapabilities), "capabilities",
          "must be in [1, 64]");
  require(spec.failure_margin >= 0 && spec.failure_margin < spec.agents, "failure_margin",
          "must be in [0, agents - 1]");
  require(spec.area_m > 0 && std::isfinite(spec.area_m), "area_m", "must be > 0");
  require(spec.min_duration_s >= 0 && spec.max_duration_s >= spec.min_duration_s, "duration",
          "need 0 <= min_duration_s <= max_duration_s");
  // Each capability needs failure_margin + 1 holders; an agent can hold several, so this only
  // asks that the team is at least that large.
  Rng rng(spec.seed);
  const std::vector<GridCell> cells = spec.map ? largestRegion(*spec.map) : std::vector<GridCell>{};
  const auto where = [&](Rng& r) {
    if (!spec.map) return Vec2{round2(r.uniform(0, spec.area_m)), round2(r.uniform(0, spec.area_m))};
    return spec.map->map().centreOf(cells[r.below(static_cast<std::uint32_t>(cells.size()))]);
  };
  Mission m;
  m.map = spec.map;
  m.name = spec.name;
  m.v_max = spec.v_max;
  m.return_to_start = spec.return_to_start;
  for (int c = 0; c < spec.capabilities; ++c) {
    const int base = c % 8;
    m.capabilities.push_back(c < 8 ? kCapabilityNames[base]
                                   : std::string(kCapabilityNames[base]) + "_" + std::to_string(c / 8));
  }
  for (int a = 0; a < spec.agents; ++a) {
    Agent agent;
    agent.name = "agent_" + std::to_string(a);
    agent.position = where(rng);
    // Heterogeneous team: each agent gets each capability with probability 1/2 (at least one).
    for (int c = 0; c < spec.capabilities; ++c) {
      if (rng.chance(0.5)) agent.capabilities |= CapabilityMask{1} << c;
    }
    if (!agent.capabilities) agent.capabilities = CapabilityMask{1} << rng.below(spec.capabilities);
    m.agents.push_back(agent);
  }
  addHolders(m, spec.failure_margin + 1, rng);
  for (int t = 0; t < spec.tasks; ++t) {
    Task task;
    task.name = "task_" + std::to_string(t);
    task.position = where(rng);
    task.capability = static_cast<int>(rng.below(spec.capabilities));
    task.duration_s = std::round(rng.uniform(spec.min_duration_s, spec.max_duration_s));
    m.tasks.push_back(task);
  }
  validateMission(m, "(generated " + spec.name + ")");
  return m;
}

}  // namespace glocal
