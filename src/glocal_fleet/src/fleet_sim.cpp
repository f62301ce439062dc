#include "glocal_fleet/fleet_sim.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "glocal_core/grid_travel.h"
#include "glocal_core/travel.h"

namespace glocal_fleet {

Fault parseFault(const glocal::Mission& mission, const std::string& text) {
  const auto bad = [&](const std::string& why) {
    return std::invalid_argument("fault '" + text + "': " + why + " (expected ROBOT:stop|abort|freeze@SECONDS)");
  };
  const std::size_t colon = text.find(':'), at = text.find('@');
  if (colon == std::string::npos || at == std::string::npos || at < colon) throw bad("not ROBOT:KIND@SECONDS");
  Fault f;
  f.robot = mission.agentIndex(text.substr(0, colon));
  if (f.robot < 0) throw bad("no robot '" + text.substr(0, colon) + "' in the mission");
  const std::string kind = text.substr(colon + 1, at - colon - 1);
  if (kind == "stop") {
    f.kind = FaultKind::Stop;
  } else if (kind == "abort") {
    f.kind = FaultKind::Abort;
  } else if (kind == "freeze") {
    f.kind = FaultKind::Freeze;
  } else {
    throw bad("unknown kind '" + kind + "'");
  }
  const std::string seconds = text.substr(at + 1);
  std::size_t used = 0;
  try {
    f.at_s = std::stod(seconds, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != seconds.size() || !std::isfinite(f.at_s) || f.at_s < 0.0) {
    throw bad("'" + seconds + "' is not a time >= 0 s");
  }
  return f;
}

FleetSim::FleetSim(const glocal::Mission& mission, std::vector<Fault> faults)
    : mission_(mission), faults_(std::move(faults)) {
  for (std::size_t a = 0; a < mission.agents.size(); ++a) {
    Robot r;
    r.pose = mission.agents[a].position;
    r.speed = mission.speedOf(static_cast<int>(a));
    robots_.push_back(r);
  }
  std::stable_sort(faults_.begin(), faults_.end(), [](const Fault& a, const Fault& b) { return a.at_s < b.at_s; });
}

bool FleetSim::setGoal(int robot, const glocal::Vec2& goal, std::string& why) {
  Robot& r = robots_[robot];
  if (!std::isfinite(goal.x) || !std::isfinite(goal.y)) {
    why = "the goal is not a finite position";
    return false;
  }
  if (const glocal::GridTravel* map = mission_.travel()) {
    if (!map->onFreeCell(goal)) {
      why = "the goal is off the map or on an obstacle";
      return false;
    }
    if (map->region(goal) != map->region(r.pose)) {
      why = "no free path leads to the goal";
      return false;
    }
  }
  r.goal = goal;
  r.moving = false;
  return true;
}

void FleetSim::cancel(int robot) {
  robots_[robot].goal.reset();
  robots_[robot].moving = false;
}

void FleetSim::applyFaults(std::vector<GoalEvent>& events) {
  while (!faults_.empty() && faults_.front().at_s <= now_s_) {
    const Fault f = faults_.front();
    faults_.erase(faults_.begin());
    Robot& r = robots_[f.robot];
    switch (f.kind) {
      case FaultKind::Stop:
        r.stopped = true;
        r.moving = false;
        break;
      case FaultKind::Abort:
        if (r.goal) {
          r.goal.reset();
          r.moving = false;
          events.push_back({f.robot, GoalEnd::Aborted, "blocked (injected fault)"});
        } else {
          ++r.aborts_due;  // the next goal; several such faults: as many goals in a row
        }
        break;
      case FaultKind::Freeze:
        r.frozen = r.pose;
        r.frozen_yaw = r.yaw;
        break;
    }
  }
}

std::vector<GoalEvent> FleetSim::step(double dt_s) {
  std::vector<GoalEvent> events;
  now_s_ += dt_s;
  applyFaults(events);
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    Robot& r = robots_[i];
    r.moving = false;
    if (r.goal && r.aborts_due > 0) {  // an Abort fault that came while it had no goal
      --r.aborts_due;
      r.goal.reset();
      events.push_back({static_cast<int>(i), GoalEnd::Aborted, "blocked (injected fault)"});
      continue;
    }
    if (!r.goal || r.stopped) continue;
    const double left = glocal::travelDistance(mission_.travel(), r.pose, *r.goal);
    const double step = r.speed * dt_s;
    const glocal::Vec2 before = r.pose;
    if (step >= left) {
      r.pose = *r.goal;
      r.goal.reset();
      events.push_back({static_cast<int>(i), GoalEnd::Succeeded, ""});
    } else {
      r.pose = glocal::travelToward(mission_.travel(), r.pose, *r.goal, step, left);
      r.moving = true;
    }
    if (r.pose.x != before.x || r.pose.y != before.y) r.yaw = std::atan2(r.pose.y - before.y, r.pose.x - before.x);
  }
  return events;
}

glocal::Vec2 FleetSim::reportedPose(int robot) const {
  const Robot& r = robots_[robot];
  return r.frozen ? *r.frozen : r.pose;
}

double FleetSim::reportedYaw(int robot) const {
  const Robot& r = robots_[robot];
  return r.frozen ? r.frozen_yaw : r.yaw;
}

}  // namespace glocal_fleet
