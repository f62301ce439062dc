# glocal_ros_free(TARGET): TARGET is ROS-free by construction (docs/design.md, "ROS-free cores"):
# configuring fails when it is linked with a ROS library (roscpp and its parts, or the project's
# glocal_ros / glocal_msgs), and an undefined symbol — a ROS call compiled in without its
# library — fails its link (-Wl,--no-undefined; not under the sanitizers, whose runtimes a
# shared library leaves to the executable). Call it after target_link_libraries(TARGET ...).
function(glocal_ros_free target)
  get_target_property(libs ${target} LINK_LIBRARIES)
  foreach(lib IN LISTS libs)
    if(lib MATCHES "(^|/)(lib)?(roscpp|rosconsole|roslib|rostime|cpp_common|xmlrpcpp|roscpp_serialization|glocal_ros|glocal_msgs)([._]|$)")
      message(FATAL_ERROR "${target} must be ROS-free (glocal_ros_free) but links ${lib}")
    endif()
  endforeach()
  if(NOT GLOCAL_SANITIZE)
    target_link_options(${target} PRIVATE -Wl,--no-undefined)
  endif()
endfunction()

# glocal_tool(TARGET): TARGET is one of the suite's commands (docs/getting-started.md): on PATH once
# a workspace's setup.bash is sourced — a link in the devel space's bin/, a copy in the install
# space's bin/ — and still where rosrun finds it (lib/<package>). Call it after add_executable.
function(glocal_tool target)
  set(bin ${CATKIN_DEVEL_PREFIX}/${CATKIN_GLOBAL_BIN_DESTINATION})
  add_custom_command(TARGET ${target} POST_BUILD
    COMMAND ${CMAKE_COMMAND} -E make_directory ${bin}
    COMMAND ${CMAKE_COMMAND} -E create_symlink $<TARGET_FILE:${target}> ${bin}/$<TARGET_FILE_NAME:${target}>
    VERBATIM)
  install(TARGETS ${target} RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION})
endfunction()
