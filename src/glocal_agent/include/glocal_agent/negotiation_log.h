#pragma once
// What an agent says of a negotiation it ran and of the follow-up of its re-plan: the lines its
// node logs, at rosconsole's levels. ROS-free, so the words do not depend on where it runs.
#include <cstdint>
#include <string>
#include <vector>

#include "glocal_agent/negotiator.h"
#include "glocal_core/mission.h"
#include "glocal_core/replan_retry.h"
#include "glocal_core/run_config.h"

namespace glocal_agent {

enum class LogLevel { Info, Warn, Error };

struct LogLine {
  LogLevel level;
  std::string text;
};

// `agent` ran `job` (`run`: t_w and the re-plan strategy, for the wording).
std::vector<LogLine> negotiationLines(const glocal::Mission& mission, const std::string& agent,
                                      const NegotiationJob& job, const NegotiationSummary& summary,
                                      const glocal::RunConfig& run);
// The follow-up of the re-plan `agent` asked for at `tick`; `stopped`: the node is shutting down
// (a plan not served then is no error).
std::vector<LogLine> followUpLines(const std::string& agent, std::uint32_t tick, const glocal::ReplanFollowUp& follow,
                                   bool stopped);

}  // namespace glocal_agent
