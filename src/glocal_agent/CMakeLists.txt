cmake_minimum_required(VERSION 3.10)
project(glocal_agent)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra -Werror)

find_package(catkin REQUIRED COMPONENTS actionlib geometry_msgs glocal_core glocal_msgs glocal_planner glocal_ros move_base_msgs nav_msgs nodelet pluginlib roscpp tf2_ros)
find_package(Threads REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}
  CATKIN_DEPENDS actionlib geometry_msgs glocal_core glocal_msgs glocal_planner glocal_ros move_base_msgs nav_msgs nodelet pluginlib roscpp tf2_ros
)

include_directories(include ${catkin_INCLUDE_DIRS})

# ROS-free core.
add_library(${PROJECT_NAME}
  src/agent_core.cpp
  src/agent_session.cpp
  src/agent_state_machine.cpp
  src/negotiation_log.cpp
  src/negotiator.cpp
  src/plan_watch.cpp
  src/planner_lookahead.cpp
  src/repair_forecast.cpp
  src/repair_strategy.cpp
  src/reply_collector.cpp
  src/robot_watch.cpp
  src/route_executor.cpp
  src/seeded_replies.cpp
  src/willingness.cpp
)
target_link_libraries(${PROJECT_NAME} glocal_core glocal_planner Threads::Threads)
glocal_ros_free(${PROJECT_NAME})

# The agent's ROS side, built once: the agent_node executable (one process per agent) and the
# nodelet (many agents in one process: agents_node, or any nodelet manager).
add_library(${PROJECT_NAME}_nodelet src/agent_messages.cpp src/agent_node.cpp src/agent_node_navigation.cpp
  src/agent_node_nodelet.cpp src/agent_node_outputs.cpp src/agent_node_params.cpp src/agent_node_port.cpp
  src/agent_node_update_cache.cpp src/agent_node_world.cpp)
target_link_libraries(${PROJECT_NAME}_nodelet ${PROJECT_NAME} ${catkin_LIBRARIES} Threads::Threads)
add_dependencies(${PROJECT_NAME}_nodelet ${catkin_EXPORTED_TARGETS})
add_executable(agent_node src/agent_main.cpp)
target_link_libraries(agent_node ${PROJECT_NAME}_nodelet ${catkin_LIBRARIES})
add_executable(agents_node src/agents_main.cpp)
target_link_libraries(agents_node ${PROJECT_NAME}_nodelet ${catkin_LIBRARIES})

install(TARGETS agent_node agents_node ${PROJECT_NAME} ${PROJECT_NAME}_nodelet
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(${PROJECT_NAME}_test
    test/test_ablations.cpp
    test/test_agent_core.cpp
    test/test_agent_session.cpp
    test/test_lookahead.cpp
    test/test_navigated_route.cpp
    test/test_negotiation_log.cpp
    test/test_negotiator.cpp
    test/test_plan_watch.cpp
    test/test_precedence_execution.cpp
    test/test_research.cpp
    test/test_reply_collector.cpp
    test/test_route_executor.cpp
    test/test_state_machine.cpp
    test/test_willingness.cpp)
  target_link_libraries(${PROJECT_NAME}_test ${PROJECT_NAME} ${GTEST_MAIN_LIBRARIES})
  # Message conversions of the node (no master needed).
  catkin_add_gtest(${PROJECT_NAME}_messages_test test/test_agent_messages.cpp)
  target_link_libraries(${PROJECT_NAME}_messages_test ${PROJECT_NAME}_nodelet ${catkin_LIBRARIES} ${GTEST_MAIN_LIBRARIES})
  add_dependencies(${PROJECT_NAME}_messages_test ${catkin_EXPORTED_TARGETS})
  # The world an agent follows and the keyframe it asks for: a gtest inside a rostest (own master).
  find_package(rostest REQUIRED)
  add_rostest_gtest(${PROJECT_NAME}_world_follower_test test/world_follower.test test/test_world_follower.cpp)
  target_link_libraries(${PROJECT_NAME}_world_follower_test ${PROJECT_NAME}_nodelet ${catkin_LIBRARIES} ${GTEST_LIBRARIES})
endif()
