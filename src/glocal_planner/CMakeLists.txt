cmake_minimum_required(VERSION 3.10)
project(glocal_planner)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra -Werror)
# The planner's hot loops call functions of their own library; by default a shared library's
# exported functions may be interposed, so GCC neither inlines them nor calls them directly (every
# call goes through the PLT). Nobody interposes these.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-fno-semantic-interposition)
endif()

find_package(catkin REQUIRED COMPONENTS glocal_core glocal_msgs glocal_ros roscpp)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(YAML_CPP REQUIRED yaml-cpp)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}
  CATKIN_DEPENDS glocal_core glocal_msgs glocal_ros roscpp
)

include_directories(include ${catkin_INCLUDE_DIRS} ${YAML_CPP_INCLUDE_DIRS})

# ROS-free GA library.
add_library(${PROJECT_NAME}
  src/chromosome.cpp
  src/enhanced_planner.cpp
  src/enhanced_search.cpp
  src/enhanced_tail_exchange.cpp
  src/enhanced_two_opt.cpp
  src/evaluator.cpp
  src/evaluator_bound.cpp
  src/ga_params.cpp
  src/genetic_planner.cpp
  src/mission_planner.cpp
  src/mutations.cpp
  src/precedence_repair.cpp
  src/random_chromosomes.cpp
)
target_link_libraries(${PROJECT_NAME} glocal_core ${YAML_CPP_LIBRARIES})
# Calls between the library's own files bind inside it (no PLT hop): the GA's inner loop calls
# mutate, retime and shrinkBound for every mutated child.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_property(TARGET ${PROJECT_NAME} APPEND_STRING PROPERTY LINK_FLAGS " -Wl,-Bsymbolic-functions")
endif()
glocal_ros_free(${PROJECT_NAME})

# glocal_plan reads planner.yaml from glocal_bringup's config/ at run time (glocal_core/bringup_config.h).
add_executable(glocal_plan src/glocal_plan_main.cpp)
target_link_libraries(glocal_plan ${PROJECT_NAME})
glocal_ros_free(glocal_plan)
glocal_tool(glocal_plan)

add_executable(glocal_check src/glocal_check_main.cpp)
target_link_libraries(glocal_check ${PROJECT_NAME})
glocal_ros_free(glocal_check)
glocal_tool(glocal_check)

# The planner node (ROS wrapper of the library).
add_executable(glocal_fuzz src/glocal_fuzz_main.cpp)
target_link_libraries(glocal_fuzz ${PROJECT_NAME} Threads::Threads)
glocal_ros_free(glocal_fuzz)
glocal_tool(glocal_fuzz)

add_executable(planner_node src/planner_main.cpp src/planner_node.cpp)
target_link_libraries(planner_node ${PROJECT_NAME} ${catkin_LIBRARIES} Threads::Threads)
add_dependencies(planner_node ${catkin_EXPORTED_TARGETS})

install(TARGETS glocal_check glocal_fuzz glocal_plan ${PROJECT_NAME} planner_node
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
# The launch files run it as bash $(find glocal_planner)/scripts/glocal_check.bash (share/ once installed).
install(FILES scripts/glocal_check.bash DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/scripts)

if(CATKIN_ENABLE_TESTING)
  # The tests read the committed parameter files.
  set(GLOCAL_CONFIG_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../../config")
  catkin_add_gtest(${PROJECT_NAME}_test
    test/test_mutations.cpp
    test/test_genetic_planner.cpp
    test/test_ga_params.cpp
    test/test_incremental.cpp
    test/test_sketches.cpp
    test/test_precedence.cpp
    test/test_enhanced_search.cpp
    test/reference_mutations.cpp
    test/test_helpers.cpp)
  target_compile_definitions(${PROJECT_NAME}_test PRIVATE
    GLOCAL_CONFIG_DIR="${GLOCAL_CONFIG_DIR}")
  target_link_libraries(${PROJECT_NAME}_test ${PROJECT_NAME} ${catkin_LIBRARIES} ${GTEST_MAIN_LIBRARIES})

  # The CLI's exit codes and messages, end to end.
  add_test(NAME ${PROJECT_NAME}_cli
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test/test_glocal_plan_cli.py
            $<TARGET_FILE:glocal_plan> ${GLOCAL_CONFIG_DIR} $<TARGET_FILE:glocal_check>)
  # Enhanced mode's quality at a fixed, deterministic budget against recorded makespans.
  add_test(NAME ${PROJECT_NAME}_enhanced_quality
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test/test_enhanced_quality.py
            $<TARGET_FILE:glocal_plan> ${CMAKE_CURRENT_SOURCE_DIR}/../../benchmarks/mtsp ${GLOCAL_CONFIG_DIR})
endif()
