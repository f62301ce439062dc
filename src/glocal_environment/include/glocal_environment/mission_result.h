#pragma once
// The result of a finished run (docs/design.md §4–6, docs/file-formats.md, "Result" and its YAML file.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "glocal_core/mission.h"
#include "glocal_environment/world_book.h"

namespace glocal_environment {

// Why an agent failed: the paper's injected failure, or a real fault the environment detected
// (docs/faults.md: its process died (crash) or it went silent for agent_timeout_s (hang), or
// (motion: navigation, docs/robots.md) what the robot's navigation reported (navigation): goals
// that failed too often in a row or a pose that stopped updating, or one goal it could not reach.
enum class FailureCause { Injected, Crash, Hang, Navigation };
const char* name(FailureCause cause);
// What a failure took: the agent (full, the paper's and every real fault's) or one capability of
// it (partial, environment/failure_kind; the agent keeps working on the tasks it still can), or
// one task its navigation could not reach (blocked, motion: navigation: the robot stays, the
// others negotiate the task, which it no longer takes).
enum class FailureExtent { Full, Partial, Blocked };
const char* name(FailureExtent extent);

struct FailureRecord {
  int agent = -1;
  std::uint32_t tick = 0;   // tick the failure was announced (the repair's t_f)
  std::string repaired_by;  // "agents" | "planner" | "" (mission ended first, or nothing to repair)
  FailureCause cause = FailureCause::Injected;
  std::uint32_t detected_tick = 0;  // crash | hang: the tick being collected when it was detected
  FailureExtent kind = FailureExtent::Full;
  int capability = -1;              // partial: the capability lost (mission index)
  std::vector<int> tasks = {};      // the tasks it left to repair (mission indices), in order
  // Wall time, repaired by the agents: the tick at which their round was found over (its t_rp).
  std::optional<std::uint32_t> repaired_tick = std::nullopt;
};

// A planner re-plan on the timeline: requested at the end of one tick, in effect from another.
struct ReplanInterval {
  std::uint32_t requested_tick = 0;
  std::uint32_t effective_tick = 0;
};

struct MissionResult {
  std::string approach;
  std::uint64_t seed = 0;
  std::uint32_t makespan_ticks = 0;
  double tick_s = 1.0;
  // Wall time (time: wall): ticks came every tick_s / time_scale wall seconds; the file then also
  // gives the makespan and each failure in seconds.
  bool wall = false;
  double time_scale = 1.0;
  std::vector<FailureRecord> failures;
  int replans_planner = 0;
  int replans_agents = 0;
  std::vector<ReplanInterval> replan_intervals;  // in request order
  double wall_time_s = 0.0;
  std::string aborted;  // "" = ran to the end; else why the mission had to stop
};

std::string resultToYaml(const glocal::Mission& mission, const WorldBook& world, const MissionResult& result);
// Written to PATH.tmp and renamed, so a reader never sees half a file. Throws on I/O errors.
void writeResult(const std::string& path, const std::string& yaml);
// The one line that ends the environment's log: how the mission ended, its figures, the file.
std::string summaryLine(const glocal::Mission& mission, const WorldBook& world, const MissionResult& result,
                        const std::string& result_file);

}  // namespace glocal_environment
