cmake_minimum_required(VERSION 3.10)
project(glocal_viz)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra -Werror)

find_package(catkin REQUIRED COMPONENTS geometry_msgs glocal_core glocal_msgs glocal_ros roscpp visualization_msgs)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}
  CATKIN_DEPENDS geometry_msgs glocal_core glocal_msgs glocal_ros roscpp visualization_msgs
)

include_directories(include ${catkin_INCLUDE_DIRS})

# ROS-free core: what a mission looks like, as marker specifications.
add_library(${PROJECT_NAME} src/mission_view.cpp)
target_link_libraries(${PROJECT_NAME} glocal_core)
glocal_ros_free(${PROJECT_NAME})

add_executable(viz_node src/viz_main.cpp src/viz_node.cpp)
target_link_libraries(viz_node ${PROJECT_NAME} ${catkin_LIBRARIES})
add_dependencies(viz_node ${catkin_EXPORTED_TARGETS})

install(TARGETS ${PROJECT_NAME} viz_node
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
catkin_install_python(PROGRAMS scripts/record_ready.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(${PROJECT_NAME}_test test/test_mission_view.cpp test/test_marker_conversion.cpp src/viz_node.cpp)
  target_link_libraries(${PROJECT_NAME}_test ${PROJECT_NAME} ${catkin_LIBRARIES} ${GTEST_MAIN_LIBRARIES})
  add_dependencies(${PROJECT_NAME}_test ${catkin_EXPORTED_TARGETS})
endif()
