#include "glocal_core/mission_map.h"

#include <cmath>
#include <filesystem>
#include <new>
#include <sstream>

#include "glocal_core/mission_error.h"

namespace glocal {

namespace {

std::string showPoint(const Vec2& p) {
  std::ostringstream out;
  out << "[" << p.x << ", " << p.y << "]";
  return out.str();
}

std::string showCell(const GridCell& c) {
  return "cell (" + std::to_string(c.col) + ", " + std::to_string(c.row) + ")";
}

struct NamedPoint {
  std::string field;  // e.g. tasks[3].position
  std::string name;   // e.g. task t3
  Vec2 at;
};

std::vector<NamedPoint> pointsOf(const Mission& m) {
  std::vector<NamedPoint> points;
  for (std::size_t i = 0; i < m.agents.size(); ++i)
    points.push_back({"agents[" + std::to_string(i) + "].position", "agent " + m.agents[i].name, m.agents[i].position});
  for (std::size_t i = 0; i < m.tasks.size(); ++i)
    points.push_back({"tasks[" + std::to_string(i) + "].position", "task " + m.tasks[i].name, m.tasks[i].position});
  for (std::size_t i = 0; i < m.depots.size(); ++i)
    points.push_back({"depots[" + std::to_string(i) + "]", "depot " + std::to_string(i), m.depots[i]});
  return points;
}

}  // namespace

std::string mapFormatOf(const std::string& file) {
  const std::string extension = std::filesystem::path(file).extension().string();
  return extension == ".map" ? "movingai" : (extension == ".yaml" || extension == ".yml") ? "map_server" : "";
}

std::shared_ptr<const GridTravel> loadMissionMap(const MapSource& source, const std::string& mission_file) {
  try {
    GridMap map = source.format == "movingai" ? readMovingAiMap(source.path, source.cell_size_m, source.origin)
                                              : readMapServerMap(source.path);
    MapSource read = source;
    if (source.format == "map_server") {
      read.cell_size_m = map.resolution;
      read.origin = map.origin;
    }
    return std::make_shared<const GridTravel>(read, std::move(map));
  } catch (const MapError& e) {
    const bool radius = std::string(e.what()).rfind("robot radius", 0) == 0;
    std::ostringstream value;
    value << source.robot_radius_m;
    throw MissionError(mission_file, radius ? "map.robot_radius" : "map.file", radius ? value.str() : source.file,
                       std::string("cannot use the map: ") + e.what());
  } catch (const std::bad_alloc&) {
    throw MissionError(mission_file, "map.file", source.file, "cannot use the map: not enough memory to hold it");
  }
}

void snapToMap(Mission& m) {
  const GridTravel& map = *m.map;
  for (Agent& a : m.agents) a.position = map.snap(a.position);
  for (Task& t : m.tasks) t.position = map.snap(t.position);
  for (Vec2& d : m.depots) d = map.snap(d);
}

void validateOnMap(const Mission& m, const std::string& source) {
  if (!m.map) return;
  const GridTravel& map = *m.map;
  const std::vector<NamedPoint> points = pointsOf(m);
  for (const NamedPoint& p : points) {
    const GridCell cell = map.map().cellOf(p.at);
    if (!map.map().inside(cell)) {
      // The cell as it would be (cellOf stops at the map's edge).
      const GridMap& g = map.map();
      std::ostringstream where;
      where << "cell (" << std::floor((p.at.x - g.origin.x) / g.resolution) << ", "
            << std::floor((p.at.y - g.origin.y) / g.resolution) << ") lies outside the map " << map.source().file
            << " (" << g.width << " x " << g.height << " cells)";
      throw MissionError(source, p.field, showPoint(p.at), where.str());
    }
    if (!map.map().free(cell)) {
      const bool inflated = map.asRead().free(cell);
      throw MissionError(source, p.field, showPoint(p.at),
                         p.name + " stands on " + showCell(cell) +
                             (inflated ? ", within the robot radius of an obstacle" : ", an obstacle") +
                             " of the map " + map.source().file + " (it must lie on a free cell)");
    }
  }
  // One region: a task no robot can drive to makes the mission infeasible before it starts.
  const NamedPoint& first = points.front();
  for (const NamedPoint& p : points) {
    if (map.region(p.at) == map.region(first.at)) continue;
    throw MissionError(source, p.field, showPoint(p.at),
                       p.name + " at " + showCell(map.map().cellOf(p.at)) + " cannot be reached from " + first.name +
                           " at " + showCell(map.map().cellOf(first.at)) + ": no free path joins them on the map " +
                           map.source().file + " (an unreachable point makes the mission infeasible)");
  }
}

}  // namespace glocal
