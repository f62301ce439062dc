#pragma once
// The environment node's journal (docs/faults.md, "The environment respawns"): where it lives
// and what a respawned environment reads back from it. Only where roslaunch respawns the node
// (benchmark.launch sets environment/respawn): there the file is
// <ROS log directory>/environment_journal_<launch id>.log, beside the nodes' logs, and its header
// names the launch (environment/launch_id, else /run_id), so another launch's journal is never
// replayed.
#include <ros/node_handle.h>

#include <memory>

#include "glocal_environment/environment_session.h"
#include "glocal_environment/session_journal.h"

namespace glocal_environment {

struct EnvironmentJournal {
  std::shared_ptr<JournalFile> file;  // shared with the session's sink
  Resumption resumed;                 // what a previous life of this run left (nothing on a first start)
  // An orderly end (the mission over, or roslaunch stopping the launch): the file is removed, so
  // a grid of runs leaves no journals behind (a late entry goes to the unlinked file). A crash
  // leaves it for the respawn.
  void discard();
};

// Opens the run's journal, replays a previous life's entries into the fresh `session` and
// journals to the file from now on; a write that fails is logged once (a respawn would then
// lose what follows). Throws naming the file on an unreadable or mismatched journal.
std::unique_ptr<EnvironmentJournal> openJournal(const ros::NodeHandle& nh, EnvironmentSession& session, double now_s);

// The result message of an environment that could not start where roslaunch respawns it: the
// mission ends with `aborted` naming the error (mission_end ends the launch), instead of a
// respawn loop on the same bad input.
void announceStartFailure(const std::string& error);

}  // namespace glocal_environment
