#include "glocal_environment/environment_node_journal.h"

#include <glocal_msgs/MissionResult.h>
#include <ros/file_log.h>
#include <ros/ros.h>

#include <atomic>
#include <cstdio>

namespace glocal_environment {

namespace {
// The launch's own id (benchmark.launch: environment/launch_id, a fresh $(anon) name per
// launch), else the master's /run_id, which launches on one roscore share.
std::string journalPath(const ros::NodeHandle& nh, std::string& launch_id) {
  if (!nh.getParam("environment/launch_id", launch_id) || launch_id.empty()) {
    if (!nh.getParam("/run_id", launch_id) || launch_id.empty()) launch_id = "unknown";
  }
  std::string dir = ros::file_log::getLogDirectory();
  if (dir.empty()) dir = "/tmp";
  return dir + "/environment_journal_" + launch_id + ".log";
}
}  // namespace

std::unique_ptr<EnvironmentJournal> openJournal(const ros::NodeHandle& nh, EnvironmentSession& session, double now_s) {
  std::string launch_id;
  const std::string path = journalPath(nh, launch_id);
  auto journal = std::make_unique<EnvironmentJournal>();
  journal->file = std::make_shared<JournalFile>(path, launch_id, ros::WallTime::now().toSec());
  try {
    journal->resumed = session.replay(journal->file->previous(), now_s);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("journal " + path + ": " + e.what());
  }
  if (journal->resumed.entries > 0) {
    ROS_WARN("environment: respawned; %zu journal entries replayed from %s", journal->resumed.entries, path.c_str());
  }
  std::shared_ptr<JournalFile> file = journal->file;
  session.journalTo([file, warned = std::make_shared<std::atomic<bool>>(false)](const std::string& line) {
    if (!file->append(line) && !warned->exchange(true))
      ROS_ERROR("environment: %s; a respawned environment could not resume this run", file->error().c_str());
  });
  return journal;
}

void EnvironmentJournal::discard() { std::remove(file->path().c_str()); }

void announceStartFailure(const std::string& error) {
  ros::NodeHandle nh;
  bool respawned_by_launch = false;
  nh.getParam("environment/respawn", respawned_by_launch);
  if (!respawned_by_launch) return;
  ros::Publisher pub = nh.advertise<glocal_msgs::MissionResult>("mission_result", 1, /*latch=*/true);
  glocal_msgs::MissionResult msg;
  msg.aborted = "the environment could not start: " + error;
  pub.publish(msg);
  // Latched: mission_end takes it once connected (it is up before tick 0 can come).
  const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(3.0);
  while (pub.getNumSubscribers() == 0 && ros::ok() && ros::WallTime::now() < until) ros::WallDuration(0.05).sleep();
  ros::WallDuration(0.5).sleep();
}

}  // namespace glocal_environment
