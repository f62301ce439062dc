#include "glocal_viz/viz_node.h"

#include <cmath>

#include "glocal_core/number_format.h"
#include "glocal_ros/params.h"

namespace glocal_viz {

namespace {
std::uint8_t markerType(Shape shape) {
  using visualization_msgs::Marker;
  switch (shape) {
    case Shape::Sphere: return Marker::SPHERE;
    case Shape::Cube: return Marker::CUBE;
    case Shape::Cylinder: return Marker::CYLINDER;
    case Shape::LineStrip: return Marker::LINE_STRIP;
    case Shape::LineList: return Marker::LINE_LIST;
    case Shape::Arrow: return Marker::ARROW;
    case Shape::Text: return Marker::TEXT_VIEW_FACING;
  }
  return Marker::SPHERE;
}
}  // namespace

visualization_msgs::MarkerArray toMarkerArray(const std::vector<MarkerSpec>& specs, const std::string& frame_id) {
  visualization_msgs::MarkerArray array;
  visualization_msgs::Marker clear;
  clear.header.frame_id = frame_id;
  clear.action = visualization_msgs::Marker::DELETEALL;
  array.markers.push_back(clear);
  for (const MarkerSpec& s : specs) {
    visualization_msgs::Marker m;
    m.header.frame_id = frame_id;  // stamp 0: RViz draws it in the fixed frame, live or from a bag
    m.ns = s.ns;
    m.id = s.id;
    m.type = markerType(s.shape);
    m.action = visualization_msgs::Marker::ADD;
    m.pose.position.x = s.position.x;
    m.pose.position.y = s.position.y;
    m.pose.position.z = s.position.z;
    m.pose.orientation.w = 1.0;
    m.scale.x = s.scale.x;
    m.scale.y = s.scale.y;
    m.scale.z = s.scale.z;
    m.color.r = s.color.r;
    m.color.g = s.color.g;
    m.color.b = s.color.b;
    m.color.a = s.color.a;
    for (const Point& p : s.points) {
      geometry_msgs::Point q;
      q.x = p.x;
      q.y = p.y;
      q.z = p.z;
      m.points.push_back(q);
    }
    m.text = s.text;
    array.markers.push_back(m);
  }
  return array;
}

WorldView worldFromMsg(const glocal_msgs::WorldState& msg) {
  WorldView w;
  w.tick = msg.tick;
  for (const auto& a : msg.agents) {
    AgentView v;
    v.name = a.agent;
    v.position = {a.x, a.y};
    v.mode = a.state <= static_cast<std::uint8_t>(AgentMode::Broken) ? static_cast<AgentMode>(a.state) : AgentMode::Idle;
    v.route = a.allocated_tasks;
    v.lost_capabilities = a.lost_capabilities;
    w.agents.push_back(v);
  }
  w.completed_tasks = msg.completed_tasks;
  w.broken_agents = msg.broken_agents;
  w.replan_pending = msg.replan_pending;
  w.replan_requested_tick = msg.replan_requested_tick;
  return w;
}

VizNode::VizNode(ros::NodeHandle& nh, ros::NodeHandle& nh_private) : nh_(nh) {
  (void)nh_private;  // the node's keys are viz/<key> of the run namespace
  view_ = std::make_unique<MissionView>(glocal_ros::loadMissionParam(nh));
  const double rate_hz = glocal_ros::requireDouble(nh, "viz/publish_rate_hz");
  if (!(rate_hz > 0 && std::isfinite(rate_hz))) {
    glocal_ros::badParam(nh, "viz/publish_rate_hz", glocal::shortestDouble(rate_hz), "must be > 0 Hz");
  }
  frame_id_ = glocal_ros::requireString(nh, "viz/frame_id");
  if (frame_id_.empty()) glocal_ros::badParam(nh, "viz/frame_id", frame_id_, "must name a frame, e.g. map");

  markers_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("markers", 2, /*latch=*/true);
  const ros::TransportHints fast = ros::TransportHints().tcpNoDelay();
  world_sub_ = nh_.subscribe("world_state", 16, &VizNode::onWorld, this, fast);
  help_sub_ = nh_.subscribe("help_request", 256, &VizNode::onHelpRequest, this, fast);
  reply_sub_ = nh_.subscribe("willingness_reply", 1024, &VizNode::onReply, this, fast);
  allocation_sub_ = nh_.subscribe("task_allocation", 256, &VizNode::onAllocation, this, fast);
  failure_sub_ = nh_.subscribe("failure", 16, &VizNode::onFailure, this, fast);
  // Wall time paces the output, so a bag replayed at any rate (or paused) is drawn alike.
  publish_timer_ = nh_.createWallTimer(ros::WallDuration(1.0 / rate_hz), &VizNode::publishIfChanged, this);
  ROS_INFO("viz: markers in frame %s, at most %.1f Hz", frame_id_.c_str(), rate_hz);
}

void VizNode::onWorld(const glocal_msgs::WorldState& msg) {
  view_->onWorld(worldFromMsg(msg));
  changed_ = true;
}
void VizNode::onHelpRequest(const glocal_msgs::HelpRequest& msg) {
  view_->onHelpRequest(msg.requester, msg.request_id, msg.task, msg.tick);
  changed_ = true;
}
void VizNode::onReply(const glocal_msgs::WillingnessReply& msg) {
  view_->onReply(msg.requester, msg.request_id, msg.responder, msg.task, msg.willingness, msg.tick);
  changed_ = true;
}
void VizNode::onAllocation(const glocal_msgs::TaskAllocation& msg) {
  view_->onAllocation(msg.negotiator, msg.request_id, msg.tick);
  changed_ = true;
}
void VizNode::onFailure(const glocal_msgs::FailureNotice& msg) {
  view_->onFailure(msg.agent, msg.cause, msg.kind);
  changed_ = true;
}

void VizNode::publishIfChanged(const ros::WallTimerEvent&) {
  if (!changed_) return;
  changed_ = false;
  markers_pub_.publish(toMarkerArray(view_->markers(), frame_id_));
}

}  // namespace glocal_viz
