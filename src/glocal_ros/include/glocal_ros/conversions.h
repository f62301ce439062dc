#pragma once
// glocal_msgs <-> core types. Names in messages, indices in the core.
#include <glocal_msgs/Heartbeat.h>
#include <glocal_msgs/Plan.h>
#include <glocal_msgs/RequestReplan.h>
#include <glocal_msgs/TickReport.h>
#include <glocal_msgs/WorldState.h>

#include <string>
#include <vector>

#include "glocal_core/mission.h"
#include "glocal_core/plan.h"
#include "glocal_core/planning_problem.h"

namespace glocal_ros {

// Mid-mission state for re-planning: positions, broken agents, completed tasks, and (with
// keep_in_progress) a task kept with its owner when on-site work on it has started. Throws
// MissionError on unknown names.
glocal::MissionProgress progressFromWorld(const glocal::Mission& mission, const glocal_msgs::WorldState& world,
                                          bool keep_in_progress);

glocal_msgs::Plan planToMsg(const glocal::Mission& mission, const glocal::Plan& plan);

// assignments[a] = mission task indices of mission agent a; agents absent from the message get
// none. Throws MissionError on unknown names.
std::vector<std::vector<int>> assignmentsFromMsg(const glocal::Mission& mission, const glocal_msgs::Plan& plan);

std::vector<std::string> taskNames(const glocal::Mission& mission, const std::vector<int>& tasks);
std::vector<int> taskIndices(const glocal::Mission& mission, const std::vector<std::string>& names,
                             const std::string& context);

// One barrier report (READY, UPDATE or LEAVING); an UPDATE of the environment names the agents
// whose reports the tick still needs (glocal_clock/tick_barrier.h).
glocal_msgs::TickReport tickReport(const std::string& reporter, std::uint32_t tick, std::uint8_t kind,
                                   const std::vector<std::string>& awaited = {});

glocal_msgs::RequestReplan replanCall(const std::string& requester, std::uint32_t tick);
glocal_msgs::Heartbeat heartbeat(const std::string& sender, std::uint64_t seq);

}  // namespace glocal_ros
