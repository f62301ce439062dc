#include "glocal_core/mission_io.h"

#include "glocal_core/atomic_file.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "glocal_core/ectsp.h"
#include "glocal_core/mission_error.h"
#include "glocal_core/mission_map.h"
#include "glocal_core/mission_validation.h"
#include "glocal_core/number_format.h"
#include "glocal_core/tsplib.h"

namespace glocal {

namespace {

// Reads typed fields from YAML nodes and turns every yaml-cpp failure into a MissionError that
// names the field path (e.g. "tasks[3].duration") and the text found there.
class FieldReader {
 public:
  explicit FieldReader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& field, const YAML::Node& node, const std::string& problem) const {
    throw MissionError(source_, field, show(node), problem);
  }

  static std::string show(const YAML::Node& node) {
    if (!node.IsDefined() || node.IsNull()) return "";
    if (node.IsScalar()) return node.Scalar();
    YAML::Node flow = YAML::Clone(node);
    flow.SetStyle(YAML::EmitterStyle::Flow);
    YAML::Emitter out;
    out << flow;
    std::string text = out.c_str();
    return text.size() > 80 ? text.substr(0, 77) + "..." : text;
  }

  YAML::Node child(const YAML::Node& map, const std::string& key, const std::string& field,
                   bool required) const {
    YAML::Node node = map[key];
    if (required && (!node.IsDefined() || node.IsNull())) fail(field, node, "required field is missing");
    return node;
  }

  void onlyKeys(const YAML::Node& map, const std::string& prefix, const std::set<std::string>& keys) const {
    for (const auto& kv : map) {
      // `? [a, b]: 1` or `{x: 1}: 2` make keys that are not names (found by glocal_fuzz).
      if (!kv.first.IsScalar()) fail(prefix.empty() ? "(key)" : prefix, kv.first, "a key must be a plain name");
      const std::string key = kv.first.Scalar();
      if (!keys.count(key)) {
        fail(prefix.empty() ? key : prefix + "." + key, kv.second, "unknown field");
      }
    }
  }

  void requireMap(const YAML::Node& node, const std::string& field) const {
    if (!node.IsMap()) fail(field, node, "must be a mapping");
  }
  void requireSequence(const YAML::Node& node, const std::string& field) const {
    if (!node.IsSequence()) fail(field, node, "must be a list");
  }

  std::string text(const YAML::Node& node, const std::string& field) const {
    if (!node.IsScalar()) fail(field, node, "must be a string");
    return node.Scalar();
  }

  double number(const YAML::Node& node, const std::string& field) const {
    if (!node.IsScalar()) fail(field, node, "must be a number");
    try {
      return node.as<double>();
    } catch (const YAML::Exception&) {
      fail(field, node, "must be a number");
    }
  }

  bool boolean(const YAML::Node& node, const std::string& field) const {
    if (!node.IsScalar()) fail(field, node, "must be true or false");
    try {
      return node.as<bool>();
    } catch (const YAML::Exception&) {
      fail(field, node, "must be true or false");
    }
  }

  Vec2 position(const YAML::Node& node, const std::string& field) const {
    if (!node.IsSequence() || node.size() != 2) fail(field, node, "must be a list [x, y] in metres");
    return Vec2{number(node[0], field + "[0]"), number(node[1], field + "[1]")};
  }

  std::vector<std::string> texts(const YAML::Node& node, const std::string& field) const {
    requireSequence(node, field);
    std::vector<std::string> out;
    for (std::size_t i = 0; i < node.size(); ++i) out.push_back(text(node[i], field + "[" + std::to_string(i) + "]"));
    return out;
  }

  const std::string& source() const { return source_; }

 private:
  std::string source_;
};

// mission: name, v_max, return_to_start, objective.
void parseHeader(const YAML::Node& root, const FieldReader& r, Mission& m) {
  const YAML::Node header = r.child(root, "mission", "mission", true);
  r.requireMap(header, "mission");
  r.onlyKeys(header, "mission", {"name", "v_max", "return_to_start", "objective"});
  m.name = r.text(r.child(header, "name", "mission.name", true), "mission.name");
  if (header["v_max"].IsDefined()) m.v_max = r.number(header["v_max"], "mission.v_max");
  if (header["return_to_start"].IsDefined()) {
    m.return_to_start = r.boolean(header["return_to_start"], "mission.return_to_start");
  }
  if (header["objective"].IsDefined()) {
    const YAML::Node objective = header["objective"];
    r.requireMap(objective, "mission.objective");
    r.onlyKeys(objective, "mission.objective", {"makespan", "sum"});
    // A weight left out is 0 when the other is given: {sum: 1} is the sum of route times alone.
    m.objective.makespan = 0.0;
    if (objective["makespan"].IsDefined()) m.objective.makespan = r.number(objective["makespan"], "mission.objective.makespan");
    if (objective["sum"].IsDefined()) m.objective.sum = r.number(objective["sum"], "mission.objective.sum");
  }
}

Agent parseAgent(const YAML::Node& a, const std::string& at, const FieldReader& r, const Mission& m) {
  r.requireMap(a, at);
  r.onlyKeys(a, at, {"name", "position", "capabilities", "speed"});
  Agent agent;
  agent.name = r.text(r.child(a, "name", at + ".name", true), at + ".name");
  agent.position = r.position(r.child(a, "position", at + ".position", true), at + ".position");
  const std::string caps_field = at + ".capabilities";
  const auto caps = r.texts(r.child(a, "capabilities", caps_field, true), caps_field);
  for (std::size_t c = 0; c < caps.size(); ++c) {
    const int index = m.capabilityIndex(caps[c]);
    const std::string field = caps_field + "[" + std::to_string(c) + "]";
    if (index < 0) throw MissionError(r.source(), field, caps[c], "unknown capability (not in 'capabilities')");
    if (index >= static_cast<int>(kMaxCapabilities)) {
      throw MissionError(r.source(), field, caps[c], "capability index beyond the supported 64");
    }
    agent.capabilities |= CapabilityMask{1} << index;
  }
  if (a["speed"].IsDefined()) {
    agent.speed = r.number(a["speed"], at + ".speed");
    if (!(agent.speed > 0.0) || !std::isfinite(agent.speed))
      r.fail(at + ".speed", a["speed"], "must be a finite speed > 0 m/s");
  }
  return agent;
}

Task parseTask(const YAML::Node& t, const std::string& at, const FieldReader& r, const Mission& m) {
  r.requireMap(t, at);
  r.onlyKeys(t, at, {"name", "position", "capability", "duration", "before"});
  Task task;
  task.name = r.text(r.child(t, "name", at + ".name", true), at + ".name");
  task.position = r.position(r.child(t, "position", at + ".position", true), at + ".position");
  const YAML::Node cap = r.child(t, "capability", at + ".capability", true);
  if (cap.IsSequence()) r.fail(at + ".capability", cap, "a task needs exactly one capability");
  const std::string cap_name = r.text(cap, at + ".capability");
  task.capability = m.capabilityIndex(cap_name);
  if (task.capability < 0) {
    throw MissionError(r.source(), at + ".capability", cap_name, "unknown capability (not in 'capabilities')");
  }
  task.duration_s = r.number(r.child(t, "duration", at + ".duration", true), at + ".duration");
  return task;
}

void parsePrecedence(const YAML::Node& tasks, const FieldReader& r, Mission& m) {
  // Precedence names may point forward: resolved once every task is known.
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    const YAML::Node before = tasks[i]["before"];
    if (!before.IsDefined()) continue;
    const std::string field = "tasks[" + std::to_string(i) + "].before";
    const auto names = r.texts(before, field);
    for (std::size_t k = 0; k < names.size(); ++k) {
      const int successor = m.taskIndex(names[k]);
      if (successor < 0) {
        throw MissionError(r.source(), field + "[" + std::to_string(k) + "]", names[k], "unknown task (not in 'tasks')");
      }
      m.tasks[i].before.push_back(successor);
    }
  }
}

// map: file, format, cell_size, origin, robot_radius (docs/file-formats.md, "Mission").
MapSource parseMap(const YAML::Node& node, const FieldReader& r) {
  r.requireMap(node, "map");
  r.onlyKeys(node, "map", {"file", "format", "cell_size", "origin", "robot_radius"});
  MapSource map;
  map.file = r.text(r.child(node, "file", "map.file", true), "map.file");
  const std::filesystem::path file(map.file);
  map.path = file.is_absolute() ? map.file
                                : (std::filesystem::path(r.source()).parent_path() / file).lexically_normal().string();
  map.format = mapFormatOf(map.file);
  if (node["format"].IsDefined()) map.format = r.text(node["format"], "map.format");
  if (map.format != "movingai" && map.format != "map_server") {
    r.fail(node["format"].IsDefined() ? "map.format" : "map.file",
           node["format"].IsDefined() ? node["format"] : node["file"],
           "the map format must be movingai (.map) or map_server (.yaml)");
  }
  const bool movingai = map.format == "movingai";
  for (const char* key : {"cell_size", "origin"}) {
    if (!movingai && node[key].IsDefined())
      r.fail(std::string("map.") + key, node[key], "a map_server map gives it in its own YAML");
  }
  if (movingai) {
    const YAML::Node size = r.child(node, "cell_size", "map.cell_size", true);
    map.cell_size_m = r.number(size, "map.cell_size");
    if (!(map.cell_size_m > 0.0) || !std::isfinite(map.cell_size_m))
      r.fail("map.cell_size", size, "must be a cell size > 0 m");
    if (node["origin"].IsDefined()) map.origin = r.position(node["origin"], "map.origin");
    if (!std::isfinite(map.origin.x) || !std::isfinite(map.origin.y))
      r.fail("map.origin", node["origin"], "must be finite");
  }
  if (node["robot_radius"].IsDefined()) {
    map.robot_radius_m = r.number(node["robot_radius"], "map.robot_radius");
    if (!(map.robot_radius_m >= 0.0) || !std::isfinite(map.robot_radius_m)) {
      r.fail("map.robot_radius", node["robot_radius"], "must be a radius >= 0 m");
    }
  }
  return map;
}

Mission parseRoot(const YAML::Node& root, const FieldReader& r) {
  r.requireMap(root, "(document)");
  r.onlyKeys(root, "", {"mission", "capabilities", "agents", "tasks", "depots", "map"});
  Mission m;
  parseHeader(root, r, m);
  m.capabilities = r.texts(r.child(root, "capabilities", "capabilities", true), "capabilities");
  const YAML::Node agents = r.child(root, "agents", "agents", true);
  r.requireSequence(agents, "agents");
  for (std::size_t i = 0; i < agents.size(); ++i)
    m.agents.push_back(parseAgent(agents[i], "agents[" + std::to_string(i) + "]", r, m));
  const YAML::Node tasks = r.child(root, "tasks", "tasks", true);
  r.requireSequence(tasks, "tasks");
  for (std::size_t i = 0; i < tasks.size(); ++i)
    m.tasks.push_back(parseTask(tasks[i], "tasks[" + std::to_string(i) + "]", r, m));
  parsePrecedence(tasks, r, m);
  const YAML::Node depots = root["depots"];
  if (depots.IsDefined()) {
    r.requireSequence(depots, "depots");
    for (std::size_t d = 0; d < depots.size(); ++d) {
      m.depots.push_back(r.position(depots[d], "depots[" + std::to_string(d) + "]"));
    }
  }
  if (root["map"].IsDefined()) m.map = loadMissionMap(parseMap(root["map"], r), r.source());
  validateMission(m, r.source());
  if (m.map) snapToMap(m);
  return m;
}

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

Mission parseMission(const std::string& yaml_text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::ParserException& e) {
    throw MissionError(source, "(syntax)", "line " + std::to_string(e.mark.line + 1) + ", column " +
                                               std::to_string(e.mark.column + 1),
                       "malformed YAML: " + e.msg);
  }
  return parseRoot(root, FieldReader(source));
}

Mission loadMission(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw MissionError(path, "(file)", path, "cannot open mission file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parseMission(buffer.str(), path);
}

namespace {
// The mission's map entry, its file relative to `folder` when one is given (where the mission is
// written), else as the mission named it.
void emitMap(YAML::Emitter& out, const MapSource& map, const std::string& folder) {
  std::string file = map.file;
  if (!folder.empty()) {
    file = std::filesystem::relative(std::filesystem::absolute(map.path), std::filesystem::absolute(folder)).string();
  }
  out << YAML::Key << "map" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "file" << YAML::Value << file;
  out << YAML::Key << "format" << YAML::Value << map.format;
  if (map.format == "movingai") {
    out << YAML::Key << "cell_size" << YAML::Value << shortestDouble(map.cell_size_m);
    out << YAML::Key << "origin" << YAML::Value << YAML::Flow << YAML::BeginSeq << shortestDouble(map.origin.x)
        << shortestDouble(map.origin.y) << YAML::EndSeq;
  }
  out << YAML::Key << "robot_radius" << YAML::Value << shortestDouble(map.robot_radius_m);
  out << YAML::EndMap;
}
}  // namespace

std::string missionToYaml(const Mission& m) { return missionToYaml(m, ""); }

std::string missionToYaml(const Mission& m, const std::string& folder) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "mission" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << m.name;
  out << YAML::Key << "v_max" << YAML::Value << shortestDouble(m.v_max);
  out << YAML::Key << "return_to_start" << YAML::Value << m.return_to_start;
  // The ECTSP extensions only when used: every older mission file reads and writes as before.
  if (!m.objective.isDefault()) {
    out << YAML::Key << "objective" << YAML::Value << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "makespan" << YAML::Value << shortestDouble(m.objective.makespan);
    out << YAML::Key << "sum" << YAML::Value << shortestDouble(m.objective.sum) << YAML::EndMap;
  }
  out << YAML::EndMap;
  out << YAML::Key << "capabilities" << YAML::Value << YAML::Flow << m.capabilities;
  out << YAML::Key << "agents" << YAML::Value << YAML::BeginSeq;
  for (const Agent& a : m.agents) {
    out << YAML::BeginMap;
    out << YAML::Key << "name" << YAML::Value << a.name;
    out << YAML::Key << "position" << YAML::Value << YAML::Flow << YAML::BeginSeq << shortestDouble(a.position.x) << shortestDouble(a.position.y)
        << YAML::EndSeq;
    out << YAML::Key << "capabilities" << YAML::Value << YAML::Flow << m.capabilityNames(a.capabilities);
    if (a.speed > 0.0) out << YAML::Key << "speed" << YAML::Value << shortestDouble(a.speed);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::Key << "tasks" << YAML::Value << YAML::BeginSeq;
  for (const Task& t : m.tasks) {
    out << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "name" << YAML::Value << t.name;
    out << YAML::Key << "position" << YAML::Value << YAML::Flow << YAML::BeginSeq << shortestDouble(t.position.x) << shortestDouble(t.position.y)
        << YAML::EndSeq;
    out << YAML::Key << "capability" << YAML::Value << m.capabilities[t.capability];
    out << YAML::Key << "duration" << YAML::Value << shortestDouble(t.duration_s);
    if (!t.before.empty()) {
      out << YAML::Key << "before" << YAML::Value << YAML::Flow << YAML::BeginSeq;
      for (int successor : t.before) out << m.tasks[successor].name;
      out << YAML::EndSeq;
    }
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  if (!m.depots.empty()) {
    out << YAML::Key << "depots" << YAML::Value << YAML::BeginSeq;
    for (const Vec2& d : m.depots) {
      out << YAML::Flow << YAML::BeginSeq << shortestDouble(d.x) << shortestDouble(d.y) << YAML::EndSeq;
    }
    out << YAML::EndSeq;
  }
  if (m.map) emitMap(out, m.map->source(), folder);
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

void saveMission(const Mission& mission, const std::string& path) {
  try {
    const std::string folder = std::filesystem::path(path).parent_path().string();
    writeFileAtomically(path, missionToYaml(mission, folder.empty() ? "." : folder));
  } catch (const std::runtime_error& e) {
    throw MissionError(path, "(file)", path, std::string("cannot write mission file: ") + e.what());
  }
}

Mission loadMissionOrTsplib(const std::string& path, int tsp_agents) {
  if (endsWith(path, ".tsp")) return loadTsplib(path, tsp_agents);
  if (isEctspFolder(path)) return loadEctsp(path);
  return loadMission(path);
}

}  // namespace glocal
