// A respawned environment's session rebuilt from its predecessor's journal (session_journal.h):
// every entry through the call that took it the first time.
#include <stdexcept>

#include "glocal_environment/environment_session.h"

namespace glocal_environment {

Resumption EnvironmentSession::replay(const std::vector<std::string>& entries, double now_s) {
  Resumption out;
  for (const std::string& line : entries) {
    ++out.entries;
    try {
      replayOne(parseJournalLine(line), now_s, out);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("entry " + std::to_string(out.entries) + ": " + e.what());
    }
  }
  return out;
}

// Each entry through the call that took it; one its predecessor took and this session does not
// means the journal is another run's.
void EnvironmentSession::replayOne(const JournalEntry& e, double now_s, Resumption& out) {
  const auto agent = [&](int a) -> const std::string& {
    if (a < 0 || a >= static_cast<int>(mission_.agents.size()))
      throw std::invalid_argument("no agent " + std::to_string(a));
    return mission_.agents[a].name;
  };
  bool taken = true;
  switch (e.kind) {
    case JournalEntry::Kind::Report:
      taken = acceptReport(e.report);
      break;
    case JournalEntry::Kind::Plan:
      // An initial plan counts even when not taken; one that serves an orphaned re-plan ends it.
      if (planArrived(e.plan_id, e.tick, e.effective_tick)) out.orphaned_replan.reset();
      break;
    case JournalEntry::Kind::TaskLock: {
      if (e.task < 0 || e.task >= static_cast<int>(mission_.tasks.size())) throw std::invalid_argument("no task");
      taken = lockTask(agent(e.agent), mission_.tasks[e.task].name, e.acquire).granted;
      break;
    }
    case JournalEntry::Kind::PlannerLock:
      taken = lockPlanner(agent(e.agent), e.acquire).result.granted;
      break;
    case JournalEntry::Kind::Left: {
      agent(e.agent);  // in range
      const std::optional<Departure> left = agentLeft(e.agent, e.cause);
      taken = left.has_value();
      if (left && left->orphaned_replan) out.orphaned_replan = left->orphaned_replan;
      break;
    }
    case JournalEntry::Kind::AbortReplan:
      taken = abortUnservedReplan(e.tick);
      out.orphaned_replan.reset();
      break;
    case JournalEntry::Kind::Close:
      out.unannounced = closeTick(now_s);
      taken = out.unannounced.has_value();
      break;
    case JournalEntry::Kind::Announced: {
      std::vector<std::string> told;
      for (int a : e.told) told.push_back(agent(a));
      announced(e.tick, told);
      if (out.unannounced && out.unannounced->tick == e.tick) out.unannounced.reset();
      break;
    }
    case JournalEntry::Kind::RoundReported:
      taken = roundReported(e.agent, e.tick);
      break;
    case JournalEntry::Kind::Blocked:
      taken = taskBlocked(e.agent, e.task, e.tick);
      break;
    case JournalEntry::Kind::End:
      out.result = e.why ? finishEarly(e.wall_time_s, *e.why) : finish(e.wall_time_s);
      taken = out.result.has_value();
      if (taken) out.unannounced.reset();
      break;
  }
  if (!taken) throw std::invalid_argument("not taken as it was before (another mission, seed or parameters?)");
}

}  // namespace glocal_environment
