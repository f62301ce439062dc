#pragma once
// What the master lists right now (its getSystemState): publishers per topic and the services.
// One XML-RPC call answers for every topic and service at once, where a ros::service::exists
// per service costs a master lookup and a TCP probe each (n^2 of them at start-up with n agents).
#include <cstddef>
#include <map>
#include <set>
#include <string>

namespace glocal_ros {

struct MasterState {
  bool reached = false;                             // false: the master did not answer
  std::map<std::string, std::size_t> publishers;    // topic -> number of publishers
  std::set<std::string> services;                   // resolved service names
};

MasterState queryMasterState();

}  // namespace glocal_ros
