# Top level of the GLocal catkin workspace.
#
# Works both as `cmake -S . -B build` and as `catkin_make --source .` (catkin_make refuses a
# CMakeLists.txt in the base path unless the base path is the source space). Packages live under
# src/; build/ and devel/ carry a CATKIN_IGNORE so the package crawl never descends into them.
cmake_minimum_required(VERSION 3.10)
project(glocal_workspace)

# Debian's ROS Python modules are only visible to /usr/bin/python3 (a pyenv python3 may be first
# on PATH); catkin's code generators must run under it.
if(NOT PYTHON_EXECUTABLE)
  set(PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python used by catkin")
endif()
if(NOT CATKIN_DEVEL_PREFIX)
  set(CATKIN_DEVEL_PREFIX "${CMAKE_SOURCE_DIR}/devel" CACHE PATH "catkin devel space")
endif()
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
file(MAKE_DIRECTORY "${CATKIN_DEVEL_PREFIX}")
# catkin bakes the environment of ctest's test commands (build/catkin_generated/env_cached.sh)
# at configure time and only puts existing folders on PYTHONPATH: without this, the first build
# of a fresh clone could not import the generated glocal_msgs Python modules in rostests.
file(MAKE_DIRECTORY "${CATKIN_DEVEL_PREFIX}/lib/python3/dist-packages")
file(WRITE "${CATKIN_DEVEL_PREFIX}/CATKIN_IGNORE" "")
file(WRITE "${CMAKE_BINARY_DIR}/CATKIN_IGNORE" "")

set(CATKIN_TOPLEVEL TRUE)
# As catkin's toplevel.cmake: makes find_package(catkin) pull in all of catkin's CMake API.
set(CATKIN_TOPLEVEL_FIND_PACKAGE TRUE)
find_package(catkin REQUIRED NO_POLICY_SCOPE)
unset(CATKIN_TOPLEVEL_FIND_PACKAGE)
catkin_workspace()
