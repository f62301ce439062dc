#pragma once
// Where the parameter files are: the config/ of the glocal_bringup package, found the way catkin
// lays a workspace out — <prefix>/share/glocal_bringup/config, for the devel or install space
// <prefix> that the running binary belongs to (<prefix>/lib/<package>/<binary>), else for the
// first workspace on CMAKE_PREFIX_PATH that has one. Never a source path compiled in, so an
// install space is self-contained. ROS-free (no rospack): the tools that use it run without ROS.
#include <string>

namespace glocal {

// The folder, holding planner.yaml; throws std::runtime_error naming every place looked at.
std::string bringupConfigDir();

// The same search from an explicit binary path and CMAKE_PREFIX_PATH value (for tests).
std::string bringupConfigDir(const std::string& binary, const std::string& cmake_prefix_path);

}  // namespace glocal
