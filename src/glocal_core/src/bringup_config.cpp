#include "glocal_core/bringup_config.h"

#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <vector>

namespace glocal {

namespace fs = std::filesystem;

namespace {

const char* const kShare = "share/glocal_bringup/config";

bool holdsConfig(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(dir / "planner.yaml", ec);
}

}  // namespace

std::string bringupConfigDir(const std::string& binary, const std::string& cmake_prefix_path) {
  std::vector<fs::path> tried;
  if (!binary.empty()) {
    // <prefix>/lib/<package>/<binary> (rosrun's), or <prefix>/bin/<binary> (the command on PATH)
    const fs::path dir = fs::path(binary).parent_path();
    if (dir.filename() == "bin") tried.push_back(dir.parent_path() / kShare);
    tried.push_back(dir.parent_path().parent_path() / kShare);
  }
  std::stringstream prefixes(cmake_prefix_path);
  for (std::string prefix; std::getline(prefixes, prefix, ':');) {
    if (!prefix.empty()) tried.push_back(fs::path(prefix) / kShare);
  }
  for (const auto& dir : tried) {
    if (holdsConfig(dir)) return dir.lexically_normal().string();
  }
  std::string where;
  for (const auto& dir : tried) where += "\n  " + dir.lexically_normal().string();
  throw std::runtime_error("cannot find glocal_bringup's config/ (planner.yaml) in" +
                           (where.empty() ? std::string(" any place: no binary path, CMAKE_PREFIX_PATH empty") : where) +
                           "\nsource a GLocal workspace's setup.bash, or name the folder (--config-dir / --config)");
}

std::string bringupConfigDir() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  const char* prefix_path = std::getenv("CMAKE_PREFIX_PATH");
  return bringupConfigDir(ec ? std::string() : self.string(), prefix_path ? prefix_path : "");
}

}  // namespace glocal
