#pragma once
// glocal_msgs <-> the environment's core types (names in messages, indices in the core), for the
// environment node. Conversions only: no rule lives here.
#include <glocal_msgs/AgentState.h>
#include <glocal_msgs/Departures.h>
#include <glocal_msgs/FailureNotice.h>
#include <glocal_msgs/MissionResult.h>
#include <glocal_msgs/NotifyFailure.h>
#include <glocal_msgs/WorldState.h>

#include "glocal_core/mission.h"
#include "glocal_environment/environment_session.h"

namespace glocal_environment {

// The agents gone before tick 0 (latched: the others do not wait for them).
glocal_msgs::Departures departuresMsg(const std::vector<std::string>& agents);
// The notify_failure services of the agents not out of the mission (`out`, by mission index).
std::vector<std::string> notifyServices(const glocal::Mission& mission, const std::vector<bool>& out);

// An agent's state as the Referee takes it; throws on an unknown agent or task name.
AgentReport reportFromMsg(const glocal::Mission& mission, const glocal_msgs::AgentState& msg);

glocal_msgs::WorldState worldToMsg(const glocal::Mission& mission, const WorldSnapshot& world);

glocal_msgs::MissionResult resultToMsg(const glocal::Mission& mission, const WorldBook& world,
                                       const MissionResult& result);

// The notice of the failure (or allocation round) of `out`: the latched `failure` message and the
// notify_failure request every agent gets.
glocal_msgs::FailureNotice failureNotice(const glocal::Mission& mission, const TickOutcome& out);
glocal_msgs::NotifyFailure::Request noticeRequest(const glocal::Mission& mission, const TickOutcome& out);

}  // namespace glocal_environment
