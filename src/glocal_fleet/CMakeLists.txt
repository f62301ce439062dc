cmake_minimum_required(VERSION 3.10)
project(glocal_fleet)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra -Werror)

find_package(catkin REQUIRED COMPONENTS actionlib geometry_msgs glocal_core glocal_ros move_base_msgs nav_msgs roscpp
                                        tf2_ros)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}
  CATKIN_DEPENDS actionlib geometry_msgs glocal_core glocal_ros move_base_msgs nav_msgs roscpp tf2_ros
)

include_directories(include ${catkin_INCLUDE_DIRS})

# ROS-free core: the robots, their goals and faults.
add_library(${PROJECT_NAME} src/fleet_sim.cpp)
target_link_libraries(${PROJECT_NAME} glocal_core)
glocal_ros_free(${PROJECT_NAME})

add_executable(fleet_sim_node src/fleet_sim_main.cpp src/fleet_sim_node.cpp)
target_link_libraries(fleet_sim_node ${PROJECT_NAME} ${catkin_LIBRARIES})
add_dependencies(fleet_sim_node ${catkin_EXPORTED_TARGETS})

install(TARGETS fleet_sim_node ${PROJECT_NAME}
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(${PROJECT_NAME}_test test/test_fleet_sim.cpp)
  target_link_libraries(${PROJECT_NAME}_test ${PROJECT_NAME} ${GTEST_MAIN_LIBRARIES})
endif()
