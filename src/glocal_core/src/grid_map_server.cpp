// map_server's YAML + PGM maps, and inflation (grid_map.h).
#include <yaml-cpp/yaml.h>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "glocal_core/grid_map.h"

namespace glocal {

namespace {

[[noreturn]] void bad(const std::string& file, const std::string& field, const std::string& value,
                      const std::string& why) {
  throw MapError(file + ": " + field + " = '" + value + "': " + why);
}

std::string scalar(const YAML::Node& v) { return v && v.IsScalar() ? v.Scalar() : ""; }

double number(const std::string& file, const YAML::Node& doc, const std::string& field) {
  const YAML::Node v = doc[field];
  if (!v) throw MapError(file + ": " + field + " is missing");
  try {
    const double x = v.as<double>();
    if (std::isfinite(x)) return x;
  } catch (const YAML::Exception&) {
  }
  bad(file, field, scalar(v), "must be a number");
}

double element(const std::string& file, const YAML::Node& seq, std::size_t i, const std::string& name) {
  try {
    const double x = seq[i].as<double>();
    if (std::isfinite(x)) return x;
  } catch (const YAML::Exception&) {
  }
  bad(file, name, scalar(seq[i]), "must be a number");
}

// The next whitespace-separated word of a PGM header, skipping '#' comments.
std::string pgmWord(std::istream& in) {
  std::string word;
  for (int c = in.get(); c != EOF; c = in.get()) {
    if (c == '#') {
      while (c != EOF && c != '\n') c = in.get();
      if (!word.empty()) break;
      continue;
    }
    if (std::isspace(c)) {
      if (!word.empty()) break;
      continue;
    }
    word += static_cast<char>(c);
  }
  return word;
}

int pgmNumber(std::istream& in, const std::string& file, const std::string& what, int max) {
  const std::string word = pgmWord(in);
  char* end = nullptr;
  const long v = std::strtol(word.c_str(), &end, 10);
  if (word.empty() || *end != '\0' || v <= 0 || v > max)
    bad(file, what, word, "must be a whole number in [1, " + std::to_string(max) + "]");
  return static_cast<int>(v);
}

// The image's values, top row first.
std::vector<int> readPgm(const std::string& file, int& width, int& height) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw MapError(file + ": cannot read the image");
  const std::string magic = pgmWord(in);
  if (magic != "P5" && magic != "P2") bad(file, "magic", magic, "must be P5 or P2 (an 8-bit grey PGM)");
  width = pgmNumber(in, file, "width", 100000);
  height = pgmNumber(in, file, "height", 100000);
  if (static_cast<long long>(width) * height > kMaxMapCells) {
    bad(file, "width x height", std::to_string(width) + " x " + std::to_string(height),
        "more than " + std::to_string(kMaxMapCells) + " cells");
  }
  const int maxval = pgmNumber(in, file, "maxval", 255);
  std::vector<int> values(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  for (std::size_t i = 0; i < values.size(); ++i) {
    int v = 0;
    if (magic == "P5") {
      v = in.get();
      if (v == EOF)
        throw MapError(file + ": the image ends after " + std::to_string(i) + " of " + std::to_string(values.size()) +
                       " pixels");
    } else {
      const std::string word = pgmWord(in);
      if (word.empty())
        throw MapError(file + ": the image ends after " + std::to_string(i) + " of " + std::to_string(values.size()) +
                       " pixels");
      v = std::atoi(word.c_str());
    }
    if (v < 0 || v > maxval) bad(file, "pixel " + std::to_string(i), std::to_string(v), "must be in [0, maxval]");
    values[i] = v * 255 / maxval;
  }
  return values;
}

}  // namespace

GridMap readMapServerMap(const std::string& yaml_path) {
  YAML::Node doc;
  try {
    doc = YAML::LoadFile(yaml_path);
  } catch (const YAML::Exception& e) {
    throw MapError(yaml_path + ": " + e.what());
  }
  if (!doc.IsMap()) throw MapError(yaml_path + ": not a map_server map (a YAML mapping)");
  const std::string image = scalar(doc["image"]);
  if (image.empty()) throw MapError(yaml_path + ": image is missing");
  const std::string mode = scalar(doc["mode"]);
  if (doc["mode"] && mode != "trinary")
    bad(yaml_path, "mode", mode, "must be trinary (scale and raw maps are not occupancy grids)");
  GridMap map;
  map.resolution = number(yaml_path, doc, "resolution");
  if (!(map.resolution > 0)) bad(yaml_path, "resolution", scalar(doc["resolution"]), "must be > 0 m per cell");
  const YAML::Node origin = doc["origin"];
  if (!origin || !origin.IsSequence() || origin.size() != 3) throw MapError(yaml_path + ": origin must be [x, y, yaw]");
  map.origin = {element(yaml_path, origin, 0, "origin x"), element(yaml_path, origin, 1, "origin y")};
  if (element(yaml_path, origin, 2, "origin yaw") != 0.0) {
    bad(yaml_path, "origin yaw", scalar(origin[2]), "must be 0 (rotated maps are not supported)");
  }
  const double occupied = number(yaml_path, doc, "occupied_thresh");
  const double free = number(yaml_path, doc, "free_thresh");
  if (!(free >= 0 && free <= occupied && occupied <= 1)) {
    bad(yaml_path, "free_thresh", scalar(doc["free_thresh"]), "must satisfy 0 <= free_thresh <= occupied_thresh <= 1");
  }
  const std::string negate = scalar(doc["negate"]);
  if (negate != "0" && negate != "1") bad(yaml_path, "negate", negate, "must be 0 or 1");
  const std::filesystem::path image_path = std::filesystem::path(image).is_absolute()
                                               ? std::filesystem::path(image)
                                               : std::filesystem::path(yaml_path).parent_path() / image;
  const std::vector<int> values = readPgm(image_path.string(), map.width, map.height);
  map.blocked.assign(values.size(), 0);
  for (int r = 0; r < map.height; ++r) {
    for (int col = 0; col < map.width; ++col) {
      const int v =
          values[static_cast<std::size_t>(r) * static_cast<std::size_t>(map.width) + static_cast<std::size_t>(col)];
      const double occupancy = negate == "1" ? v / 255.0 : (255 - v) / 255.0;
      map.blocked[map.index({col, map.height - 1 - r})] = !(occupancy < free);
    }
  }
  return map;
}

GridMap inflate(const GridMap& map, double radius_m) {
  if (!(radius_m >= 0) || !std::isfinite(radius_m))
    throw MapError("robot radius " + std::to_string(radius_m) + " m: must be >= 0");
  GridMap out = map;
  if (radius_m / map.resolution > kMaxInflationCells) {
    throw MapError("robot radius " + std::to_string(radius_m) + " m: more than " + std::to_string(kMaxInflationCells) +
                   " cells of " + std::to_string(map.resolution) + " m");
  }
  const int reach = static_cast<int>(std::floor(radius_m / map.resolution));
  if (reach == 0) return out;
  const double limit = radius_m / map.resolution;
  for (int row = 0; row < map.height; ++row) {
    for (int col = 0; col < map.width; ++col) {
      if (!map.blocked[map.index({col, row})]) continue;
      for (int dr = -reach; dr <= reach; ++dr) {
        for (int dc = -reach; dc <= reach; ++dc) {
          const GridCell c{col + dc, row + dr};
          if (out.inside(c) && std::hypot(dc, dr) <= limit) out.blocked[out.index(c)] = 1;
        }
      }
    }
  }
  return out;
}

}  // namespace glocal
