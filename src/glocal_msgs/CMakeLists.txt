cmake_minimum_required(VERSION 3.10)
project(glocal_msgs)

find_package(catkin REQUIRED COMPONENTS message_generation)

add_message_files(FILES
  AgentState.msg
  Assignment.msg
  Departures.msg
  FailureNotice.msg
  FailureRecord.msg
  Heartbeat.msg
  HelpRequest.msg
  MissionResult.msg
  NavigationEvent.msg
  Plan.msg
  TaskAllocation.msg
  TaskCompletion.msg
  Tick.msg
  TickReport.msg
  WillingnessReply.msg
  WorldResync.msg
  WorldState.msg
  WorldUpdate.msg
)

add_service_files(FILES
  AssignTask.srv
  GetWorldState.srv
  LockPlanner.srv
  LockTask.srv
  NotifyFailure.srv
  RequestReplan.srv
)

generate_messages()

catkin_package(CATKIN_DEPENDS message_runtime)
