cmake_minimum_required(VERSION 3.10)
project(glocal_environment)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra -Werror)

find_package(catkin REQUIRED COMPONENTS glocal_core glocal_msgs glocal_ros nav_msgs roscpp)
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
pkg_check_modules(YAML_CPP REQUIRED yaml-cpp)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}
  CATKIN_DEPENDS glocal_core glocal_msgs glocal_ros nav_msgs roscpp
)

include_directories(include ${catkin_INCLUDE_DIRS} ${YAML_CPP_INCLUDE_DIRS})

# ROS-free core.
add_library(${PROJECT_NAME}
  src/environment_session.cpp
  src/environment_session_replay.cpp
  src/failure_injector.cpp
  src/liveness_monitor.cpp
  src/lock_table.cpp
  src/mission_result.cpp
  src/orphaned_replan.cpp
  src/referee.cpp
  src/referee_rounds.cpp
  src/session_journal.cpp
  src/world_book.cpp
)
target_link_libraries(${PROJECT_NAME} glocal_core ${YAML_CPP_LIBRARIES} Threads::Threads)
glocal_ros_free(${PROJECT_NAME})

add_executable(environment_node
  src/environment_main.cpp
  src/environment_messages.cpp
  src/environment_node.cpp
  src/environment_node_events.cpp
  src/environment_node_faults.cpp
  src/environment_node_journal.cpp
  src/environment_node_map.cpp
  src/environment_node_notices.cpp
  src/environment_node_params.cpp
  src/environment_node_world.cpp)
target_link_libraries(environment_node ${PROJECT_NAME} ${catkin_LIBRARIES} Threads::Threads)
add_dependencies(environment_node ${catkin_EXPORTED_TARGETS})

add_executable(mission_end_node src/mission_end_node.cpp)
target_link_libraries(mission_end_node ${catkin_LIBRARIES})
add_dependencies(mission_end_node ${catkin_EXPORTED_TARGETS})

add_executable(relay_node src/relay_main.cpp src/relay_node.cpp)
target_link_libraries(relay_node ${catkin_LIBRARIES})
add_dependencies(relay_node ${catkin_EXPORTED_TARGETS})

install(TARGETS environment_node ${PROJECT_NAME} mission_end_node relay_node
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(${PROJECT_NAME}_test
    test/test_environment_session.cpp
    test/test_failure_injector.cpp
    test/test_liveness_monitor.cpp
    test/test_lock_table.cpp
    test/test_referee.cpp
    test/test_referee_faults.cpp
    test/test_referee_research.cpp
    test/test_referee_wall.cpp
    test/test_session_journal.cpp
    test/test_world_book.cpp)
  target_link_libraries(${PROJECT_NAME}_test ${PROJECT_NAME} ${GTEST_MAIN_LIBRARIES})
endif()
