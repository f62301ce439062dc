#pragma once
// The result of a finished run (docs/design.md §4–6, README "Result") and its YAML file.
#include <cstdint>
#include <string>
#include <vector>

#include "glocal_core/mission.h"
#include "glocal_environment/world_book.h"

namespace glocal_environment {

struct FailureRecord {
  int agent = -1;
  std::uint32_t tick = 0;
  std::string repaired_by;  // "agents" | "planner" | "" (mission ended first)
};

struct MissionResult {
  std::string approach;
  std::uint64_t seed = 0;
  std::uint32_t makespan_ticks = 0;
  double tick_s = 1.0;
  std::vector<FailureRecord> failures;
  int replans_planner = 0;
  int replans_agents = 0;
  double wall_time_s = 0.0;
};

std::string resultToYaml(const glocal::Mission& mission, const WorldBook& world, const MissionResult& result);
// Written to PATH.tmp and renamed, so a reader never sees half a file. Throws on I/O errors.
void writeResult(const std::string& path, const std::string& yaml);

}  // namespace glocal_environment
