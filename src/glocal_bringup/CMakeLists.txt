cmake_minimum_required(VERSION 3.14)
project(glocal_bringup)

find_package(catkin REQUIRED)
catkin_package()

# The one copy of launch/ and config/ is at the top of the repository; launch/ and config/ here
# are symbolic links to it, so $(find glocal_bringup) finds them in the source space. The devel
# space's share/glocal_bringup/config links to it too: the ROS-free tools (glocal_sim,
# glocal_plan) look for config/ in the share directory of the prefix their binary is in
# (glocal_core/bringup_config.h), in a devel space as in an install space. (Not launch/: roslaunch
# would find each launch file twice, in the devel and the source space, and refuse both.)
set(GLOCAL_DEVEL_CONFIG "${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_SHARE_DESTINATION}/config")
if(NOT EXISTS "${GLOCAL_DEVEL_CONFIG}")
  get_filename_component(GLOCAL_CONFIG_SOURCE "${CMAKE_CURRENT_SOURCE_DIR}/config" REALPATH)
  file(CREATE_LINK "${GLOCAL_CONFIG_SOURCE}" "${GLOCAL_DEVEL_CONFIG}" SYMBOLIC)
endif()

# In an install space, copies of the folders the links point at (install(DIRECTORY) would copy
# a link as a link, pointing back into the source tree).
foreach(entry launch config)
  get_filename_component(GLOCAL_${entry}_DIR "${CMAKE_CURRENT_SOURCE_DIR}/${entry}" REALPATH)
endforeach()
#catkin_lint: ignore_once missing_install_target external_directory
install(DIRECTORY "${GLOCAL_launch_DIR}/" DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/launch)
#catkin_lint: ignore_once missing_install_target external_directory
install(DIRECTORY "${GLOCAL_config_DIR}/" DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/config)
# Run as /usr/bin/python3 $(find glocal_bringup)/scripts/machines_launch.py by benchmark.launch
# (scripts/machines_launch.py of the repository links here).
install(FILES scripts/check_launch_args.py scripts/launch_stop.py scripts/machines_launch.py DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/scripts)
# The env-loader roslaunch runs on the other machines of a multi-machine run (an executable path).
#catkin_lint: ignore_once wrong_bin_install_destination
install(PROGRAMS scripts/remote_env.sh DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/scripts)
