cmake_minimum_required(VERSION 3.10)
project(glocal_core)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra -Werror)

find_package(catkin REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(YAML_CPP REQUIRED yaml-cpp)
find_package(Boost REQUIRED COMPONENTS program_options)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}
  CFG_EXTRAS ${PROJECT_NAME}-extras.cmake  # glocal_ros_free(), for the packages that use the core
)
include(cmake/${PROJECT_NAME}-extras.cmake)

include_directories(include ${YAML_CPP_INCLUDE_DIRS})

add_library(${PROJECT_NAME}
  src/atomic_file.cpp
  src/bringup_config.cpp
  src/cli_args.cpp
  src/command_line.cpp
  src/ectsp.cpp
  src/grid_map.cpp
  src/grid_map_server.cpp
  src/grid_paths.cpp
  src/grid_travel.cpp
  src/instance_generator.cpp
  src/mission.cpp
  src/mission_io.cpp
  src/mission_map.cpp
  src/mission_validation.cpp
  src/number_format.cpp
  src/plan.cpp
  src/plan_cost.cpp
  src/planning_problem.cpp
  src/precedence.cpp
  src/replan_retry.cpp
  src/route_time.cpp
  src/routes.cpp
  src/run_config.cpp
  src/shared_schedule.cpp
  src/travel.cpp
  src/travel_table.cpp
  src/tsplib.cpp
)
target_link_libraries(${PROJECT_NAME} ${YAML_CPP_LIBRARIES} Boost::program_options)
glocal_ros_free(${PROJECT_NAME})

add_executable(glocal_generate src/generate_instance_main.cpp)
target_link_libraries(glocal_generate ${PROJECT_NAME})
glocal_ros_free(glocal_generate)
glocal_tool(glocal_generate)

# A benchmark of grid-map path tables: rosrun glocal_core glocal_path_table MAP --movingai 1.
add_executable(glocal_path_table src/path_table_main.cpp)
target_link_libraries(glocal_path_table ${PROJECT_NAME})
glocal_ros_free(glocal_path_table)

install(TARGETS ${PROJECT_NAME} glocal_generate glocal_path_table
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(${PROJECT_NAME}_test
    test/test_mission_io.cpp
    test/test_grid_map.cpp
    test/test_grid_travel.cpp
    test/test_mission_map.cpp
    test/test_mission_errors.cpp
    test/test_routes.cpp
    test/test_planning_problem.cpp
    test/test_instance_generator.cpp
    test/test_tsplib.cpp
    test/test_plan_io.cpp
    test/test_run_config.cpp
    test/test_replan_retry.cpp
    test/test_message_loss.cpp
    test/test_relink_rule.cpp
    test/test_name_index.cpp
    test/test_ectsp.cpp
    test/test_bringup_config.cpp
    test/test_command_line.cpp
    test/test_work_queue.cpp
    test/test_atomic_file.cpp
    test/test_shared_schedule.cpp
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/test)
  # The committed benchmark missions live at the workspace top (config/missions).
  target_compile_definitions(${PROJECT_NAME}_test PRIVATE
    GLOCAL_MISSIONS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../config/missions"
    GLOCAL_ECTSP_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../benchmarks/ectsp"
    GLOCAL_MAPS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../config/maps")
  find_package(Threads REQUIRED)
  target_link_libraries(${PROJECT_NAME}_test ${PROJECT_NAME} ${GTEST_MAIN_LIBRARIES} Threads::Threads)
endif()

if(CATKIN_ENABLE_TESTING)
  # Build hygiene of every package of the suite (STYLE.md: catkin_lint clean).
  find_program(CATKIN_LINT catkin_lint)
  if(CATKIN_LINT)
    add_test(NAME glocal_catkin_lint COMMAND ${CATKIN_LINT} -W2 --strict ${CMAKE_CURRENT_SOURCE_DIR}/..)
  endif()
endif()
