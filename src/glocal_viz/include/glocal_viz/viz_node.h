#pragma once
// The viz node (docs/running.md, "Watching a mission": world_state, help_request, willingness_reply,
// task_allocation and failure in, visualization_msgs/MarkerArray `markers` out. The translation
// is MissionView's (ROS-free); this node only converts and paces it.
#include <glocal_msgs/FailureNotice.h>
#include <glocal_msgs/HelpRequest.h>
#include <glocal_msgs/TaskAllocation.h>
#include <glocal_msgs/WillingnessReply.h>
#include <glocal_msgs/WorldState.h>
#include <ros/ros.h>
#include <visualization_msgs/MarkerArray.h>

#include <memory>
#include <string>

#include "glocal_viz/mission_view.h"

namespace glocal_viz {

// visualization_msgs of one frame: a DELETEALL first (whatever is gone goes), then `specs`.
visualization_msgs::MarkerArray toMarkerArray(const std::vector<MarkerSpec>& specs, const std::string& frame_id);
WorldView worldFromMsg(const glocal_msgs::WorldState& msg);

class VizNode {
 public:
  VizNode(ros::NodeHandle& nh, ros::NodeHandle& nh_private);

 private:
  void onWorld(const glocal_msgs::WorldState& msg);
  void onHelpRequest(const glocal_msgs::HelpRequest& msg);
  void onReply(const glocal_msgs::WillingnessReply& msg);
  void onAllocation(const glocal_msgs::TaskAllocation& msg);
  void onFailure(const glocal_msgs::FailureNotice& msg);
  void publishIfChanged(const ros::WallTimerEvent&);

  ros::NodeHandle nh_;
  std::string frame_id_;
  std::unique_ptr<MissionView> view_;
  bool changed_ = true;
  ros::Publisher markers_pub_;
  ros::Subscriber world_sub_, help_sub_, reply_sub_, allocation_sub_, failure_sub_;
  ros::WallTimer publish_timer_;
};

}  // namespace glocal_viz
