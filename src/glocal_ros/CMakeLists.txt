cmake_minimum_required(VERSION 3.10)
project(glocal_ros)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra -Werror)

find_package(catkin REQUIRED COMPONENTS geometry_msgs glocal_core glocal_msgs nav_msgs roscpp)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}
  CATKIN_DEPENDS geometry_msgs glocal_core glocal_msgs nav_msgs roscpp
)

include_directories(include ${catkin_INCLUDE_DIRS})

add_library(${PROJECT_NAME} src/conversions.cpp src/link_watch.cpp src/map_messages.cpp src/master_state.cpp src/params.cpp src/shared_timers.cpp
            src/world_update_messages.cpp src/xmlrpc_backlog.cpp)
target_link_libraries(${PROJECT_NAME} ${catkin_LIBRARIES})
add_dependencies(${PROJECT_NAME} ${catkin_EXPORTED_TARGETS})

install(TARGETS ${PROJECT_NAME}
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # Message conversions: no master needed.
  catkin_add_gtest(${PROJECT_NAME}_test test/test_conversions.cpp test/test_world_updates.cpp)
  target_link_libraries(${PROJECT_NAME}_test ${PROJECT_NAME} ${catkin_LIBRARIES} ${GTEST_MAIN_LIBRARIES})
  # Parameter helpers read the parameter server: a gtest inside a rostest (own master).
  find_package(rostest REQUIRED)
  add_rostest_gtest(${PROJECT_NAME}_params_test test/params.test test/test_params.cpp)
  target_link_libraries(${PROJECT_NAME}_params_test ${PROJECT_NAME} ${catkin_LIBRARIES} ${GTEST_LIBRARIES})
  # Shared timers run on roscpp's timers and callback queues: a gtest inside a rostest too.
  add_rostest_gtest(${PROJECT_NAME}_shared_timers_test test/shared_timers.test test/test_shared_timers.cpp)
  target_link_libraries(${PROJECT_NAME}_shared_timers_test ${PROJECT_NAME} ${catkin_LIBRARIES} ${GTEST_LIBRARIES})
endif()
