#pragma once
// Semantic checks shared by every way a mission comes to exist (YAML, TSPLIB, generator).
#include <string>

#include "glocal_core/mission.h"

namespace glocal {

// Throws MissionError naming `source`, the field and the value on: an empty name, v_max <= 0 or
// non-finite, no agents or tasks, duplicate or invalid names, non-finite coordinates, negative
// or non-finite durations, and a task that no agent can do.
void validateMission(const Mission& mission, const std::string& source);

// A valid ROS graph resource base name: [A-Za-z][A-Za-z0-9_]*.
bool isValidRosName(const std::string& name);

}  // namespace glocal
