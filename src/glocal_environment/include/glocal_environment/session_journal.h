#pragma once
// The environment's journal (docs/faults.md, "The environment respawns"), without ROS: every
// input the session took — agent states, plan arrivals, granted locks, departures, an abort —
// and every tick it closed and announced, one line each, in the order it took them. Replayed
// into a fresh session (the rules are deterministic: the same inputs in the same order give the
// same world book, locks, re-plan state and failure draws), it gives back the state a respawned
// environment continues from.
//
// Format: a header `glocal-journal 1 <launch id> <start, wall s since the epoch>`, then one entry per line, fields
// separated by spaces, agents and tasks by mission index, reals as C99 hex floats (exact round trip):
//   R agent tick x y mode current_task work_done_s n_allocated t... n_completed t...
//   P plan_id requested_tick effective_tick        (a plan taken)
//   T agent task 1|0                               (a task lock granted: acquire | release)
//   K agent 1|0                                    (the planner lock granted)
//   L agent injected|crash|hang                    (an agent left the mission)
//   X tick                                         (its unserved re-plan aborted the mission)
//   C                                              (the tick under way closed)
//   N tick n agent...                              (that tick announced: its report awaits them)
//   D agent tick                                   (wall time: the agent's round of tick over)
//   B agent task tick                              (navigation: the robot could not reach the task)
//   E wall_time_s                                  (the end: the mission complete)
//   A wall_time_s why...                           (the end: early, with why)
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "glocal_environment/mission_result.h"
#include "glocal_environment/world_book.h"

namespace glocal_environment {

struct JournalEntry {
  enum class Kind {
    Report,
    Plan,
    TaskLock,
    PlannerLock,
    Left,
    AbortReplan,
    Close,
    Announced,
    RoundReported,
    Blocked,
    End
  };  // End: E or A
  explicit JournalEntry(Kind k = Kind::Close) : kind(k) {}
  Kind kind;
  AgentReport report;                           // Report
  std::uint64_t plan_id = 0;                    // Plan
  std::uint32_t tick = 0;                       // Plan (requested), AbortReplan, Announced, RoundReported, Blocked
  std::uint32_t effective_tick = 0;             // Plan
  int agent = -1;                               // TaskLock, PlannerLock, Left, RoundReported, Blocked
  int task = -1;                                // TaskLock, Blocked
  bool acquire = false;                         // TaskLock, PlannerLock
  FailureCause cause = FailureCause::Injected;  // Left
  std::vector<int> told;                        // Announced
  double wall_time_s = 0.0;                     // End
  std::optional<std::string> why;               // End: ended early
};

std::string journalLine(const JournalEntry& entry);
// Throws std::invalid_argument naming what is wrong with the line.
JournalEntry parseJournalLine(const std::string& line);

// The journal file of one launch. Opening it reads the entries already there when it is this
// launch's journal (the environment respawned); a missing file, or another launch's, is started
// anew with `now_s` as the start.
class JournalFile {
 public:
  // Throws std::runtime_error naming `path` when it cannot be read or written.
  JournalFile(const std::string& path, const std::string& launch_id, double now_s);
  ~JournalFile();
  JournalFile(const JournalFile&) = delete;
  JournalFile& operator=(const JournalFile&) = delete;

  const std::string& path() const { return path_; }
  // The entries of the previous life of this run, in order (empty on a first start).
  const std::vector<std::string>& previous() const { return previous_; }
  // When the launch's first environment started [wall s since the epoch]: a respawned one counts
  // the result's wall time from it.
  double startedS() const { return started_s_; }
  // Appends one entry and hands it to the kernel at once: a process killed after append()
  // returned loses nothing (a machine that loses power may lose the last lines). False when the
  // write failed (a full disk), now or before: the journal is broken for good (error()).
  bool append(const std::string& line);
  const std::string& error() const { return error_; }

 private:
  std::string path_;
  std::vector<std::string> previous_;
  double started_s_ = 0.0;
  std::FILE* file_ = nullptr;
  std::string error_;
};

}  // namespace glocal_environment
