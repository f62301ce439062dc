#pragma once
// A stand-in for a fleet of robots running the ROS navigation stack (docs/robots.md): N robots on
// the mission's grid map, each taking one navigation goal at a time and driving the shortest free
// path to it at its speed (glocal_core/grid_travel.h), in wall time. It is a test stand-in, not a
// simulator of physics: no kinematics, no collisions between robots, no costmaps. Faults can be
// injected: a robot that stops (its goals never end), a goal aborted as blocked, a pose that
// freezes (the robot drives on, but what it reports of its pose stops changing).
#include <optional>
#include <string>
#include <vector>

#include "glocal_core/mission.h"

namespace glocal_fleet {

enum class FaultKind { Stop, Abort, Freeze };

struct Fault {
  int robot = -1;
  FaultKind kind = FaultKind::Stop;
  // Seconds after the start. Abort: the goal active then, or the next one; several Abort faults of
  // one robot at once abort that many goals in a row.
  double at_s = 0.0;
};

// "ROBOT:KIND@SECONDS" (fleet/faults in config/fleet.yaml), KIND stop | abort | freeze, e.g.
// "agent_3:abort@5". Throws std::invalid_argument naming the text and what is wrong.
Fault parseFault(const glocal::Mission& mission, const std::string& text);

enum class GoalEnd { Succeeded, Aborted };

struct GoalEvent {
  int robot = -1;
  GoalEnd end = GoalEnd::Succeeded;
  std::string why;  // for an abort
};

class FleetSim {
 public:
  // The mission's agents are the robots, at their start positions and speeds. Without a map they
  // drive straight lines.
  explicit FleetSim(const glocal::Mission& mission, std::vector<Fault> faults = {});

  // A new goal for `robot`, replacing its current one. Refused (false, `why` says why) when the
  // goal is off the map, on an obstacle, or no free path leads there.
  bool setGoal(int robot, const glocal::Vec2& goal, std::string& why);
  void cancel(int robot);  // the robot stops where it is
  // Every robot drives `dt_s` seconds; the goals that ended in it, in robot order.
  std::vector<GoalEvent> step(double dt_s);

  std::size_t size() const { return robots_.size(); }
  bool hasGoal(int robot) const { return robots_[robot].goal.has_value(); }
  // What the robot reports: its pose (frozen by a Freeze fault) and its speed now [m/s].
  glocal::Vec2 reportedPose(int robot) const;
  double reportedYaw(int robot) const;
  double speedNow(int robot) const { return robots_[robot].moving ? robots_[robot].speed : 0.0; }
  bool poseFrozen(int robot) const { return robots_[robot].frozen.has_value(); }
  double now_s() const { return now_s_; }

 private:
  struct Robot {
    glocal::Vec2 pose;
    double yaw = 0.0;
    double speed = 0.0;  // [m/s]
    std::optional<glocal::Vec2> goal;
    bool moving = false;
    bool stopped = false;                // Stop fault
    int aborts_due = 0;                  // Abort faults due with no goal to abort yet: the next goals'
    std::optional<glocal::Vec2> frozen;  // Freeze fault: the pose reported from then on
    double frozen_yaw = 0.0;
  };
  void applyFaults(std::vector<GoalEvent>& events);

  const glocal::Mission& mission_;
  std::vector<Robot> robots_;
  std::vector<Fault> faults_;  // not yet applied, by time
  double now_s_ = 0.0;
};

}  // namespace glocal_fleet
