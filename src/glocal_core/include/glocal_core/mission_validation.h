#pragma once
// Semantic checks shared by every way a mission comes to exist (YAML, TSPLIB, generator).
#include <string>
#include <vector>

#include "glocal_core/mission.h"

namespace glocal {

// Throws MissionError naming `source`, the field and the value on: an empty name, v_max <= 0 or
// non-finite, no agents or tasks, duplicate or invalid names, non-finite coordinates, negative
// or non-finite durations, and a task that no agent can do; and, for the ECTSP extensions
// (docs/design.md §14): objective weights < 0 or both 0, a speed <= 0, a non-finite depot, and in
// the precedence pairs an unknown or repeated task, a task before itself, a cycle, or a group of
// linked tasks that no single agent can do; on a map, what validateOnMap() refuses (mission_map.h).
void validateMission(const Mission& mission, const std::string& source);

// The groups of tasks linked by precedence (directly or through others), which one agent must
// do: per task, the smallest task index of its group (its own index when it is unlinked).
std::vector<int> precedenceGroups(const Mission& mission);


// A valid ROS graph resource base name: [A-Za-z][A-Za-z0-9_]*.
bool isValidRosName(const std::string& name);

}  // namespace glocal
