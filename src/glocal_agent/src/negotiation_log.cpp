#include "glocal_agent/negotiation_log.h"

#include <cstdio>

namespace glocal_agent {

std::vector<LogLine> negotiationLines(const glocal::Mission& mission, const std::string& agent,
                                      const NegotiationJob& job, const NegotiationSummary& summary,
                                      const glocal::RunConfig& run) {
  std::vector<LogLine> lines;
  const std::string whose = job.failed_agent < 0 ? "the allocation round" : mission.agents[job.failed_agent].name;
  if (!summary.timed_out.empty()) {
    char t_w[32];
    std::snprintf(t_w, sizeof t_w, "%.1f", run.reply_timeout_s);
    lines.push_back({LogLevel::Warn, agent + ": t_w = " + t_w + " s passed before every reply came, for " +
                                         std::to_string(summary.timed_out.size()) + " task(s) of " + whose});
  }
  if (!summary.failed.empty()) {
    lines.push_back({LogLevel::Info, agent + ": " + std::to_string(summary.failed.size()) + " of the tasks of " +
                                         whose + " found no helper" +
                                         (summary.replan_requested ? "; re-plan requested" : "")});
  }
  if (summary.planner_by_strategy) {
    lines.push_back({LogLevel::Info, agent + ": " + whose + " sent to the planner by replan_strategy " +
                                         glocal::name(run.replan_strategy)});
  }
  return lines;
}

std::vector<LogLine> followUpLines(const std::string& agent, std::uint32_t tick, const glocal::ReplanFollowUp& follow,
                                   bool stopped) {
  const std::string of = agent + ": re-plan of tick " + std::to_string(tick);
  const std::string more = std::to_string(follow.requests) + " more request(s)";
  if (follow.served) {
    if (follow.requests == 0) return {};
    return {{LogLevel::Warn, of + " served after " + more}};
  }
  if (stopped) return {};
  return {{LogLevel::Error, of + " not served after " + more + "; releasing the planner lock"}};
}

}  // namespace glocal_agent
