#include "glocal_core/grid_map.h"

#include <cmath>
#include <fstream>
#include <sstream>

namespace glocal {

namespace {

[[noreturn]] void fail(const std::string& where, const std::string& what) { throw MapError(where + ": " + what); }

std::string at(const std::string& path, int line) { return path + ":" + std::to_string(line); }

// "name N" on its own line: N > 0.
int header(std::istream& in, const std::string& path, int& line, const std::string& name) {
  std::string text;
  ++line;
  if (!std::getline(in, text)) fail(at(path, line), "ends before '" + name + "'");
  std::istringstream words(text);
  std::string key;
  long value = 0;
  std::string rest;
  if (!(words >> key >> value) || key != name || (words >> rest) || value <= 0 || value > 100000) {
    fail(at(path, line), "expected '" + name + " N' (N a positive whole number), got '" + text + "'");
  }
  return static_cast<int>(value);
}

bool movingAiFree(char c) { return c == '.' || c == 'G' || c == 'S'; }
bool movingAiBlocked(char c) { return c == '@' || c == 'O' || c == 'T' || c == 'W'; }

}  // namespace

GridCell GridMap::cellOf(const Vec2& p) const {
  // Far outside (or not a number) stays outside, without overflowing an int.
  const auto index = [](double v, int size) {
    const double f = std::floor(v);
    return f >= 0.0 && f < size ? static_cast<int>(f) : (f >= size ? size : -1);
  };
  return {index((p.x - origin.x) / resolution, width), index((p.y - origin.y) / resolution, height)};
}

Vec2 GridMap::centreOf(const GridCell& c) const {
  return {origin.x + (c.col + 0.5) * resolution, origin.y + (c.row + 0.5) * resolution};
}

GridMap readMovingAiMap(const std::string& path, double cell_size_m, const Vec2& origin) {
  if (!(cell_size_m > 0) || !std::isfinite(cell_size_m)) fail(path, "cell size must be > 0 m");
  std::ifstream in(path);
  if (!in) fail(path, "cannot read the file");
  int line = 1;
  std::string text;
  if (!std::getline(in, text) || text.rfind("type ", 0) != 0)
    fail(at(path, line), "expected 'type octile', got '" + text + "'");
  GridMap map;
  map.height = header(in, path, line, "height");
  map.width = header(in, path, line, "width");
  ++line;
  if (!std::getline(in, text) || text != "map") fail(at(path, line), "expected 'map', got '" + text + "'");
  if (static_cast<long long>(map.width) * map.height > kMaxMapCells) {
    fail(at(path, 3), std::to_string(map.width) + " x " + std::to_string(map.height) + " cells: more than " +
                          std::to_string(kMaxMapCells) + " cells");
  }
  map.resolution = cell_size_m;
  map.origin = origin;
  map.blocked.assign(static_cast<std::size_t>(map.width) * static_cast<std::size_t>(map.height), 0);
  for (int r = 0; r < map.height; ++r) {
    ++line;
    if (!std::getline(in, text))
      fail(at(path, line), "ends after " + std::to_string(r) + " of " + std::to_string(map.height) + " rows");
    if (!text.empty() && text.back() == '\r') text.pop_back();
    if (static_cast<int>(text.size()) != map.width) {
      fail(at(path, line),
           "row of " + std::to_string(text.size()) + " characters, the header says width " + std::to_string(map.width));
    }
    const int row = map.height - 1 - r;  // the file's first row is the top
    for (int col = 0; col < map.width; ++col) {
      const char c = text[static_cast<std::size_t>(col)];
      if (!movingAiFree(c) && !movingAiBlocked(c))
        fail(at(path, line), std::string("unknown cell '") + c + "' in column " + std::to_string(col + 1));
      map.blocked[map.index({col, row})] = movingAiBlocked(c);
    }
  }
  while (std::getline(in, text)) {
    ++line;
    if (text.find_first_not_of(" \t\r") != std::string::npos)
      fail(at(path, line), "text after the map's " + std::to_string(map.height) + " rows");
  }
  return map;
}

}  // namespace glocal
