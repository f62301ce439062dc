cmake_minimum_required(VERSION 3.10)
project(glocal_sim)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra -Werror)

find_package(catkin REQUIRED COMPONENTS glocal_agent glocal_core glocal_environment glocal_planner)
find_package(PkgConfig REQUIRED)
pkg_check_modules(YAML_CPP REQUIRED yaml-cpp)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core
  CATKIN_DEPENDS glocal_agent glocal_core glocal_environment glocal_planner
)

include_directories(include ${catkin_INCLUDE_DIRS} ${YAML_CPP_INCLUDE_DIRS})

# ROS-free driver of the cores.
add_library(${PROJECT_NAME}_core src/simulator.cpp)
target_link_libraries(${PROJECT_NAME}_core glocal_agent glocal_environment glocal_planner glocal_core)
glocal_ros_free(${PROJECT_NAME}_core)

add_executable(${PROJECT_NAME} src/glocal_sim_main.cpp)
target_link_libraries(${PROJECT_NAME} ${PROJECT_NAME}_core ${YAML_CPP_LIBRARIES})
glocal_ros_free(${PROJECT_NAME})
glocal_tool(${PROJECT_NAME})

install(TARGETS ${PROJECT_NAME} ${PROJECT_NAME}_core
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(${PROJECT_NAME}_test test/test_simulator.cpp)
  target_link_libraries(${PROJECT_NAME}_test ${PROJECT_NAME}_core ${catkin_LIBRARIES} ${GTEST_MAIN_LIBRARIES})
endif()
