#pragma once
// Mission YAML (docs/design.md §4–6, docs/file-formats.md, "Mission": load with full validation, save in the same layout.
#include <string>

#include "glocal_core/mission.h"

namespace glocal {

// Loads and validates a mission file; throws MissionError (file, field, value) on any problem.
Mission loadMission(const std::string& path);
// Same from YAML text; `source` is the name used in error messages.
Mission parseMission(const std::string& yaml_text, const std::string& source);

std::string missionToYaml(const Mission& mission);
// The same, with the map's file written relative to `folder` (where the text will be saved).
std::string missionToYaml(const Mission& mission, const std::string& folder);
void saveMission(const Mission& mission, const std::string& path);

// Loads a mission YAML, a TSPLIB .tsp file (by extension) with `tsp_agents` agents, or an ECTSP
// instance folder (glocal_core/ectsp.h).
Mission loadMissionOrTsplib(const std::string& path, int tsp_agents);

}  // namespace glocal
