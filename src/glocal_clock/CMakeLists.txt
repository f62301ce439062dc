cmake_minimum_required(VERSION 3.10)
project(glocal_clock)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra -Werror)

find_package(catkin REQUIRED COMPONENTS glocal_core glocal_msgs glocal_ros roscpp rosgraph_msgs)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}
  CATKIN_DEPENDS glocal_core glocal_msgs glocal_ros roscpp rosgraph_msgs
)

include_directories(include ${catkin_INCLUDE_DIRS})

# ROS-free core.
add_library(${PROJECT_NAME} src/tick_barrier.cpp)
target_link_libraries(${PROJECT_NAME} glocal_core)
glocal_ros_free(${PROJECT_NAME})

add_executable(clock_node src/clock_main.cpp src/clock_node.cpp)
target_link_libraries(clock_node ${PROJECT_NAME} ${catkin_LIBRARIES})
add_dependencies(clock_node ${catkin_EXPORTED_TARGETS})

install(TARGETS clock_node ${PROJECT_NAME}
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(${PROJECT_NAME}_test test/test_tick_barrier.cpp)
  target_link_libraries(${PROJECT_NAME}_test ${PROJECT_NAME} ${GTEST_MAIN_LIBRARIES})
endif()
