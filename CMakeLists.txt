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

# Sanitizer builds (docs/testing.md, "Sanitizers", scripts/sanitize.sh): -DGLOCAL_SANITIZE=address,undefined
# or =thread instruments every package of the workspace; use a build tree and devel space of
# their own (the script does), never the main one.
set(GLOCAL_SANITIZE "" CACHE STRING "Sanitizers for every package: address,undefined | thread | empty = none")
if(GLOCAL_SANITIZE)
  if(NOT GLOCAL_SANITIZE MATCHES "^(address|undefined|thread)(,(address|undefined|thread))*$")
    message(FATAL_ERROR "GLOCAL_SANITIZE = '${GLOCAL_SANITIZE}': must be a comma list of address, undefined, thread")
  endif()
  if(GLOCAL_SANITIZE MATCHES "thread" AND GLOCAL_SANITIZE MATCHES "address")
    message(FATAL_ERROR "GLOCAL_SANITIZE = '${GLOCAL_SANITIZE}': thread and address cannot be combined")
  endif()
  # -g1: line tables only, enough for a report's file:line stack, and a fraction of -g's compile time.
  add_compile_options(-fsanitize=${GLOCAL_SANITIZE} -fno-omit-frame-pointer -g1)
  add_link_options(-fsanitize=${GLOCAL_SANITIZE})
  if(GLOCAL_SANITIZE MATCHES "undefined")
    add_compile_options(-fno-sanitize-recover=undefined)  # a finding fails the test, not a log line
  endif()
  message(STATUS "GLocal: building with -fsanitize=${GLOCAL_SANITIZE}")
endif()

# ccache (docs/testing.md, "CI and its time budget"), when installed: one cache per clone, with paths
# relative to the clone, so the mutation check's scratch tree (build-mutation/ws) compiles from the
# main tree's objects. CCACHE_NOHASHDIR: the -g objects of the sanitizer trees still match.
find_program(GLOCAL_CCACHE_PROGRAM ccache)
option(GLOCAL_CCACHE "Compile through ccache when it is installed" ON)
set(GLOCAL_CCACHE_DIR "${CMAKE_SOURCE_DIR}/.ccache" CACHE PATH "ccache's cache folder")
set(GLOCAL_CCACHE_BASEDIR "${CMAKE_SOURCE_DIR}" CACHE PATH "ccache's base_dir (paths below it are hashed relative)")
if(GLOCAL_CCACHE AND GLOCAL_CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_DIR=${GLOCAL_CCACHE_DIR}
      CCACHE_BASEDIR=${GLOCAL_CCACHE_BASEDIR} CCACHE_NOHASHDIR=1 ${GLOCAL_CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${CMAKE_CXX_COMPILER_LAUNCHER})
endif()

set(CATKIN_TOPLEVEL TRUE)
# As catkin's toplevel.cmake: makes find_package(catkin) pull in all of catkin's CMake API.
set(CATKIN_TOPLEVEL_FIND_PACKAGE TRUE)
find_package(catkin REQUIRED NO_POLICY_SCOPE)
unset(CATKIN_TOPLEVEL_FIND_PACKAGE)
catkin_workspace()
