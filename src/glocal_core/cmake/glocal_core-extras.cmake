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
