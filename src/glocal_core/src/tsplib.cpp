#include "glocal_core/tsplib.h"

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "glocal_core/mission_error.h"
#include "glocal_core/mission_validation.h"

namespace glocal {

namespace {
std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::string baseName(const std::string& path) {
  std::string name = path.substr(path.find_last_of('/') + 1);
  const auto dot = name.rfind('.');
  return dot == std::string::npos ? name : name.substr(0, dot);
}

// The file's header (KEY : VALUE) and its NODE_COORD_SECTION; `in_coords`: the section was found.
struct TsplibFile {
  std::map<std::string, std::string> header;
  std::map<long, Vec2> nodes;
  bool in_coords = false;
};

TsplibFile readTsplib(const std::string& text, const std::string& source) {
  TsplibFile f;
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string t = trim(line);
    if (t.empty()) continue;
    if (t == "EOF") break;
    if (t == "NODE_COORD_SECTION") {
      f.in_coords = true;
      continue;
    }
    if (!f.in_coords) {
      const auto colon = t.find(':');
      if (colon == std::string::npos) {
        throw MissionError(source, "line " + std::to_string(line_no), t, "expected 'KEY : VALUE' or NODE_COORD_SECTION");
      }
      f.header[trim(t.substr(0, colon))] = trim(t.substr(colon + 1));
      continue;
    }
    std::istringstream row(t);
    long id = 0;
    double x = 0, y = 0;
    if (!(row >> id >> x >> y) || !std::isfinite(x) || !std::isfinite(y)) {
      throw MissionError(source, "NODE_COORD_SECTION line " + std::to_string(line_no), t,
                         "expected 'id x y' with finite coordinates");
    }
    if (!f.nodes.emplace(id, Vec2{x, y}).second) {
      throw MissionError(source, "NODE_COORD_SECTION line " + std::to_string(line_no), std::to_string(id),
                         "duplicate node id");
    }
  }
  return f;
}
}  // namespace

Mission parseTsplib(const std::string& text, const std::string& source, int agents) {
  if (agents < 1) throw MissionError(source, "--agents", std::to_string(agents), "a TSPLIB mission needs >= 1 agent");
  TsplibFile f = readTsplib(text, source);
  auto& header = f.header;
  const auto& nodes = f.nodes;
  const std::string type = header.count("EDGE_WEIGHT_TYPE") ? header["EDGE_WEIGHT_TYPE"] : "";
  if (type != "EUC_2D") throw MissionError(source, "EDGE_WEIGHT_TYPE", type, "only EUC_2D is supported");
  if (!f.in_coords) throw MissionError(source, "NODE_COORD_SECTION", "", "missing");
  if (header.count("DIMENSION")) {
    const std::string dim = header["DIMENSION"];
    if (dim != std::to_string(nodes.size())) {
      throw MissionError(source, "DIMENSION", dim, "does not match the " + std::to_string(nodes.size()) + " nodes listed");
    }
  }
  if (nodes.size() < 2 || !nodes.count(1)) {
    throw MissionError(source, "NODE_COORD_SECTION", std::to_string(nodes.size()) + " nodes",
                       "needs node 1 (the depot) and at least one other node");
  }

  Mission m;
  m.name = header.count("NAME") && !header["NAME"].empty() ? header["NAME"] : baseName(source);
  m.v_max = 1.0;
  m.return_to_start = true;
  m.capabilities = {"visit"};
  const Vec2 depot = nodes.at(1);
  for (int a = 0; a < agents; ++a) m.agents.push_back(Agent{"agent_" + std::to_string(a), depot, 1});
  for (const auto& [id, pos] : nodes) {
    if (id == 1) continue;
    m.tasks.push_back(Task{"node_" + std::to_string(id), pos, 0, 0.0});
  }
  validateMission(m, source);
  return m;
}

Mission loadTsplib(const std::string& path, int agents) {
  std::ifstream in(path);
  if (!in) throw MissionError(path, "(file)", path, "cannot open TSPLIB file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parseTsplib(buffer.str(), path, agents);
}

}  // namespace glocal
