#include "glocal_environment/mission_result.h"

#include "glocal_core/atomic_file.h"

#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "glocal_core/number_format.h"

namespace glocal_environment {

const char* name(FailureCause cause) {
  switch (cause) {
    case FailureCause::Crash: return "crash";
    case FailureCause::Hang: return "hang";
    case FailureCause::Navigation:
      return "navigation";
    case FailureCause::Injected: break;
  }
  return "injected";
}

const char* name(FailureExtent extent) {
  switch (extent) {
    case FailureExtent::Partial:
      return "partial";
    case FailureExtent::Blocked:
      return "blocked";
    case FailureExtent::Full:
      break;
  }
  return "full";
}

namespace {
// One entry of `failures:` (flow style).
void emitFailure(YAML::Emitter& out, const glocal::Mission& mission, const MissionResult& r, const FailureRecord& f) {
  out << YAML::Flow << YAML::BeginMap << YAML::Key << "agent" << YAML::Value << mission.agents[f.agent].name
      << YAML::Key << "tick" << YAML::Value << f.tick << YAML::Key << "repaired_by" << YAML::Value
      << (f.repaired_by.empty() ? "none" : f.repaired_by) << YAML::Key << "cause" << YAML::Value << name(f.cause);
  if (f.cause != FailureCause::Injected) out << YAML::Key << "detected_tick" << YAML::Value << f.detected_tick;
  out << YAML::Key << "kind" << YAML::Value << name(f.kind);
  if (r.wall) out << YAML::Key << "time_s" << YAML::Value << glocal::shortestDouble(f.tick * r.tick_s);
  if (f.repaired_tick) out << YAML::Key << "repaired_tick" << YAML::Value << *f.repaired_tick;
  if (f.kind == FailureExtent::Partial) {
    out << YAML::Key << "capability" << YAML::Value << mission.capabilities[f.capability];
  }
  out << YAML::Key << "tasks" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (int task : f.tasks) out << mission.tasks[task].name;
  out << YAML::EndSeq << YAML::EndMap;
}
}  // namespace

std::string resultToYaml(const glocal::Mission& mission, const WorldBook& world, const MissionResult& r) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "mission" << YAML::Value << mission.name;
  out << YAML::Key << "approach" << YAML::Value << r.approach;
  out << YAML::Key << "seed" << YAML::Value << r.seed;
  out << YAML::Key << "makespan_ticks" << YAML::Value << r.makespan_ticks;
  out << YAML::Key << "tick_s" << YAML::Value << glocal::shortestDouble(r.tick_s);
  if (r.wall) {  // new keys, only in wall time: a lockstep file stays as it was
    out << YAML::Key << "time" << YAML::Value << "wall";
    out << YAML::Key << "time_scale" << YAML::Value << glocal::shortestDouble(r.time_scale);
    out << YAML::Key << "makespan_s" << YAML::Value << glocal::shortestDouble(r.makespan_ticks * r.tick_s);
  }
  out << YAML::Key << "failures" << YAML::Value << YAML::BeginSeq;
  for (const auto& f : r.failures) emitFailure(out, mission, r, f);
  out << YAML::EndSeq;
  out << YAML::Key << "replans" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "planner"
      << YAML::Value << r.replans_planner << YAML::Key << "agents" << YAML::Value << r.replans_agents
      << YAML::EndMap;
  out << YAML::Key << "replan_intervals" << YAML::Value << YAML::BeginSeq;
  for (const auto& interval : r.replan_intervals) {
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "requested_tick" << YAML::Value << interval.requested_tick
        << YAML::Key << "effective_tick" << YAML::Value << interval.effective_tick << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::Key << "tasks" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "total"
      << YAML::Value << mission.tasks.size() << YAML::Key << "completed" << YAML::Value << world.completedCount()
      << YAML::Key << "executions" << YAML::Value << world.executions() << YAML::EndMap;
  out << YAML::Key << "completions" << YAML::Value << YAML::BeginMap;
  for (std::size_t t = 0; t < mission.tasks.size(); ++t) {
    const auto& c = world.completions()[t];
    if (!c) continue;
    out << YAML::Key << mission.tasks[t].name << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "agent"
        << YAML::Value << mission.agents[c->agent].name << YAML::Key << "tick" << YAML::Value << c->tick
        << YAML::Key << "travel_start_tick" << YAML::Value << c->travel_start_tick << YAML::Key
        << "work_start_tick" << YAML::Value << c->work_start_tick << YAML::EndMap;
  }
  out << YAML::EndMap;
  if (!mission.depots.empty()) {
    // The tick each agent stood at its depot with nothing left to do (docs/design.md §14); absent
    // for an agent that never got there (it failed first, or the mission was aborted).
    out << YAML::Key << "depot_arrivals" << YAML::Value << YAML::Flow << YAML::BeginMap;
    for (std::size_t a = 0; a < mission.agents.size(); ++a) {
      if (world.arrivals()[a]) out << YAML::Key << mission.agents[a].name << YAML::Value << *world.arrivals()[a];
    }
    out << YAML::EndMap;
  }
  out << YAML::Key << "wall_time_s" << YAML::Value << glocal::shortestDouble(r.wall_time_s);
  if (!r.aborted.empty()) out << YAML::Key << "aborted" << YAML::Value << r.aborted;
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

void writeResult(const std::string& path, const std::string& yaml) { glocal::writeFileAtomically(path, yaml); }

std::string summaryLine(const glocal::Mission& mission, const WorldBook& world, const MissionResult& result,
                        const std::string& result_file) {
  std::ostringstream line;
  line << "mission " << mission.name << (result.aborted.empty() ? " complete" : " ended early") << ": makespan "
       << result.makespan_ticks << " ticks, " << world.completedCount() << "/" << mission.tasks.size() << " tasks, "
       << world.executions() << " executions, " << result.failures.size() << " failures (planner "
       << result.replans_planner << ", agents " << result.replans_agents << "), wall " << std::fixed
       << std::setprecision(2) << result.wall_time_s << " s";
  if (!result_file.empty()) line << ", result " << result_file;
  return line.str();
}

}  // namespace glocal_environment
