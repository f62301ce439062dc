#pragma once
// A mission on a grid map (docs/file-formats.md, "Mission", `map:`): read the map it names, put
// every point of the mission on its cell's centre, and refuse a mission a robot could not drive:
// a point off the map or on a blocked cell (the robot radius counted), or points that no free path
// joins. Errors are MissionErrors naming the mission file, the field, the value and the cell.
#include <memory>
#include <string>

#include "glocal_core/grid_travel.h"
#include "glocal_core/mission.h"

namespace glocal {

// The format a map file's extension names: "movingai" (.map), "map_server" (.yaml, .yml), else "".
std::string mapFormatOf(const std::string& file);

// Reads `source.path` in `source.format`; a MapError becomes a MissionError on field `map.file`
// of mission file `mission_file`.
std::shared_ptr<const GridTravel> loadMissionMap(const MapSource& source, const std::string& mission_file);

// Moves every agent, task and depot of `mission` (which has a map) to the centre of its cell.
void snapToMap(Mission& mission);

// With a map: every agent, task and depot on a free cell of it, and all of them in one free region
// (one robot can reach every point from every other). Without a map: nothing to check.
void validateOnMap(const Mission& mission, const std::string& source);

}  // namespace glocal
