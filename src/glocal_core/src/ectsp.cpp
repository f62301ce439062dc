#include "glocal_core/ectsp.h"

#include <dirent.h>
#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <vector>

#include "glocal_core/mission_error.h"
#include "glocal_core/mission_validation.h"

namespace glocal {

namespace {

// One table: a header line, then rows of whitespace-separated numbers (CRLF line ends).
struct Row {
  int line = 0;
  std::string text;
  std::vector<double> values;
};

std::vector<Row> readRows(const std::string& text, const std::string& source, std::size_t min_fields,
                          const std::string& layout) {
  std::istringstream in(text);
  std::string line;
  std::vector<Row> rows;
  int line_no = 0;
  bool header = true;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    if (header) {  // the column names
      header = false;
      continue;
    }
    Row row{line_no, line, {}};
    std::istringstream fields(line);
    std::string field;
    while (fields >> field) {
      char* end = nullptr;
      const double v = std::strtod(field.c_str(), &end);
      if (end == field.c_str() || *end != '\0' || !std::isfinite(v)) {
        throw MissionError(source, "line " + std::to_string(line_no), field, "not a number (expected " + layout + ")");
      }
      row.values.push_back(v);
    }
    if (row.values.size() < min_fields) {
      throw MissionError(source, "line " + std::to_string(line_no), line,
                         "expected " + layout + ", found " + std::to_string(row.values.size()) + " fields");
    }
    rows.push_back(row);
  }
  if (header) throw MissionError(source, "(file)", "", "empty: expected a header line and rows of " + layout);
  if (rows.empty()) throw MissionError(source, "(file)", "", "no rows after the header (expected " + layout + ")");
  return rows;
}

long wholeNumber(double v, const std::string& source, const Row& row, const std::string& what) {
  if (v != std::floor(v) || std::fabs(v) > 1e9) {
    std::ostringstream text;
    text << v;
    throw MissionError(source, "line " + std::to_string(row.line), text.str(), what + " must be a whole number");
  }
  return static_cast<long>(v);
}

std::string fileText(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw MissionError(path, "(file)", path, "cannot open ECTSP table");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// The k of a folder's Cities_<k>.txt (several, none: an error).
std::string instanceKey(const std::string& folder) {
  DIR* dir = opendir(folder.c_str());
  if (dir == nullptr) throw MissionError(folder, "(folder)", folder, "cannot open ECTSP instance folder");
  std::vector<std::string> keys;
  while (const dirent* e = readdir(dir)) {
    const std::string name = e->d_name;
    if (name.size() > 11 && name.compare(0, 7, "Cities_") == 0 && name.compare(name.size() - 4, 4, ".txt") == 0) {
      keys.push_back(name.substr(7, name.size() - 11));
    }
  }
  closedir(dir);
  if (keys.size() != 1) {
    throw MissionError(folder, "(folder)", std::to_string(keys.size()) + " Cities_<k>.txt files",
                       "an ECTSP instance folder holds exactly one Cities_<k>.txt");
  }
  return keys.front();
}

std::string baseName(std::string path) {
  while (path.size() > 1 && path.back() == '/') path.pop_back();
  return path.substr(path.find_last_of('/') + 1);
}

}  // namespace

bool isEctspFolder(const std::string& path) {
  struct stat st {};
  if (stat(path.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) return false;
  try {
    instanceKey(path);
    return true;
  } catch (const MissionError&) {
    return false;
  }
}

Mission loadEctsp(const std::string& folder) {
  const std::string key = instanceKey(folder);
  EctspTables t;
  t.cities_source = folder + "/Cities_" + key + ".txt";
  t.depots_source = folder + "/Depots_" + key + ".txt";
  t.salespersons_source = folder + "/Salespersons_" + key + ".txt";
  t.cities = fileText(t.cities_source);
  t.depots = fileText(t.depots_source);
  t.salespersons = fileText(t.salespersons_source);
  std::string name = baseName(folder);
  if (name.empty() || !std::isalpha(static_cast<unsigned char>(name[0]))) name = "ectsp_" + key;
  return parseEctsp(t, name);
}

namespace {

// Colours: every one a city needs or a salesperson has, in numeric order, as capabilities.
std::map<long, int> colourCapabilities(const EctspTables& t, const std::vector<Row>& cities,
                                       const std::vector<Row>& persons, Mission& m) {
  std::set<long> colours;
  for (const Row& r : cities) colours.insert(wholeNumber(r.values[4], t.cities_source, r, "Color"));
  for (const Row& r : persons) {
    for (std::size_t c = 3; c + 2 < r.values.size(); ++c) colours.insert(wholeNumber(r.values[c], t.salespersons_source, r, "Color"));
  }
  std::map<long, int> capability;
  for (long c : colours) {
    if (c < 0) throw MissionError(t.cities_source, "Color", std::to_string(c), "a colour must be >= 0");
    capability[c] = static_cast<int>(m.capabilities.size());
    m.capabilities.push_back("color_" + std::to_string(c));
  }
  return capability;
}

void readCities(const EctspTables& t, const std::vector<Row>& cities, const std::map<long, int>& capability,
                Mission& m) {
  std::map<long, int> city_index;
  std::vector<std::pair<const Row*, long>> precede;
  for (const Row& r : cities) {
    const long id = wholeNumber(r.values[0], t.cities_source, r, "City");
    if (!city_index.emplace(id, static_cast<int>(m.tasks.size())).second) {
      throw MissionError(t.cities_source, "line " + std::to_string(r.line), std::to_string(id), "duplicate City ID");
    }
    Task task;
    task.name = "city_" + std::to_string(id);
    task.position = Vec2{r.values[1], r.values[2]};
    task.duration_s = r.values[3];
    task.capability = capability.at(wholeNumber(r.values[4], t.cities_source, r, "Color"));
    m.tasks.push_back(task);
    const long after = wholeNumber(r.values[5], t.cities_source, r, "Precede");
    if (after != -1) precede.emplace_back(&r, after);
  }
  // Precede = the city that must be visited after this one (benchmarks/ectsp/README.md).
  for (const auto& [row, after] : precede) {
    const auto it = city_index.find(after);
    if (it == city_index.end()) {
      throw MissionError(t.cities_source, "line " + std::to_string(row->line), std::to_string(after),
                         "Precede names no City of this file");
    }
    m.tasks[city_index.at(static_cast<long>(row->values[0]))].before.push_back(it->second);
  }
}

void readSalespersons(const EctspTables& t, const std::vector<Row>& persons, const std::map<long, int>& capability,
                      Mission& m) {
  std::set<long> person_ids;
  m.v_max = 0.0;
  for (const Row& r : persons) {
    const long id = wholeNumber(r.values[0], t.salespersons_source, r, "Salesperson");
    if (!person_ids.insert(id).second) {
      throw MissionError(t.salespersons_source, "line " + std::to_string(r.line), std::to_string(id), "duplicate Salesperson ID");
    }
    Agent a;
    a.name = "salesperson_" + std::to_string(id);
    a.position = Vec2{r.values[1], r.values[2]};
    for (std::size_t c = 3; c + 2 < r.values.size(); ++c) {
      a.capabilities |= CapabilityMask{1} << capability.at(static_cast<long>(r.values[c]));
    }
    a.speed = r.values[r.values.size() - 2];
    if (!(a.speed > 0.0)) {
      throw MissionError(t.salespersons_source, "line " + std::to_string(r.line), std::to_string(a.speed),
                         "Velocity must be > 0 m/s");
    }
    const long source_depot = wholeNumber(r.values.back(), t.salespersons_source, r, "sourceDepot");
    if (source_depot < 0) {
      throw MissionError(t.salespersons_source, "line " + std::to_string(r.line), std::to_string(source_depot),
                         "sourceDepot must be >= 0");
    }
    m.v_max = std::max(m.v_max, a.speed);
    m.agents.push_back(a);
  }
}

}  // namespace

Mission parseEctsp(const EctspTables& t, const std::string& name) {
  Mission m;
  m.name = name;
  m.objective = Objective{1.0, 0.1};  // the benchmark's w1, w2
  const auto cities = readRows(t.cities, t.cities_source, 6, "'City X Y Duration Color Precede'");
  const auto depots = readRows(t.depots, t.depots_source, 3, "'destinationDepot X Y'");
  const auto persons =
      readRows(t.salespersons, t.salespersons_source, 6, "'Salesperson X Y Color... Velocity sourceDepot'");
  const std::map<long, int> capability = colourCapabilities(t, cities, persons, m);
  readCities(t, cities, capability, m);
  for (const Row& r : depots) m.depots.push_back(Vec2{r.values[1], r.values[2]});
  readSalespersons(t, persons, capability, m);
  validateMission(m, t.cities_source);
  return m;
}

}  // namespace glocal
