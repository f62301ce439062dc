#pragma once
// Readiness checks against what the master lists (its getSystemState). One XML-RPC call answers
// for every service at once, where a ros::service::exists per service costs a master lookup and
// a TCP probe each (n^2 of them at start-up with n agents).
#include <ros/node_handle.h>
#include <ros/time.h>

#include <set>
#include <string>
#include <vector>

namespace glocal_ros {

// Are these services (names relative to nh) registered? A service found stays found (it is
// registered once its server listens), and the master is asked at most every 5 ms per service
// looked for (50 ms at 10 agents, 1 s at 200): its whole state grows with the team, some 200 kB
// at 200 agents, and every node waiting asking for it every 50 ms saturated it.
class ServiceCensus {
 public:
  bool allRegistered(const ros::NodeHandle& nh, const std::vector<std::string>& services);
  // After allRegistered() returned false: the services not found yet, for the "waiting for" line.
  std::string missing() const { return missing_; }

 private:
  std::string missing_;
  std::set<std::string> found_;
  ros::WallTime last_ask_;
};

// Whether the node `name` (resolved) still answers: the master keeps a killed node registered,
// so its own XML-RPC server is asked for its pid (what `rosnode ping` does). False when the
// master does not know it or it does not answer.
bool nodeAnswers(const std::string& name);
// Those of `nodes` (names relative to nh) that do not answer, joined by `separator`.
std::string silentNodes(const ros::NodeHandle& nh, const std::vector<std::string>& nodes, const std::string& separator);

}  // namespace glocal_ros
