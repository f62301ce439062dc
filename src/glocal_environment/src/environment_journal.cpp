#include "glocal_environment/environment_journal.h"

#include <glocal_msgs/MissionResult.h>
#include <ros/file_log.h>
#include <ros/ros.h>

#include <atomic>

namespace glocal_environment {

namespace {
std::string journalPath(const ros::NodeHandle& nh, std::string& run_id) {
  if (!nh.getParam("/run_id", run_id) || run_id.empty()) run_id = "unknown";
  std::string dir = ros::file_log::getLogDirectory();
  if (dir.empty()) dir = "/tmp";
  return dir + "/environment_journal_" + run_id + ".log";
}
}  // namespace

std::unique_ptr<EnvironmentJournal> openJournal(const ros::NodeHandle& nh, EnvironmentSession& session, double now_s) {
  std::string run_id;
  const std::string path = journalPath(nh, run_id);
  auto journal = std::make_unique<EnvironmentJournal>();
  journal->file = std::make_unique<JournalFile>(path, run_id);
  try {
    journal->resumed = session.replay(journal->file->previous(), now_s);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("journal " + path + ": " + e.what());
  }
  if (journal->resumed.entries > 0) {
    ROS_WARN("environment: respawned; %zu journal entries replayed from %s", journal->resumed.entries, path.c_str());
  }
  JournalFile* file = journal->file.get();
  session.journalTo([file, warned = std::make_shared<std::atomic<bool>>(false)](const std::string& line) {
    if (!file->append(line) && !warned->exchange(true))
      ROS_ERROR("environment: %s; a respawned environment could not resume this run", file->error().c_str());
  });
  return journal;
}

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
