// The viz node's conversions: MarkerSpec -> visualization_msgs, WorldState -> WorldView.
#include <gtest/gtest.h>

#include "glocal_viz/viz_node.h"

namespace {

TEST(MarkerConversion, FrameStartsWithDeleteAllThenOneMarkerPerSpec) {
  glocal_viz::MarkerSpec arrow;
  arrow.ns = "negotiations";
  arrow.id = 3;
  arrow.shape = glocal_viz::Shape::Arrow;
  arrow.scale = {0.4, 0.9, 1.5};
  arrow.color = {1, 0.5f, 0, 1};
  arrow.points = {{1, 2, 3}, {4, 5, 6}};
  glocal_viz::MarkerSpec text;
  text.shape = glocal_viz::Shape::Text;
  text.text = "planner: idle";
  text.position = {7, 8, 9};
  const auto array = glocal_viz::toMarkerArray({arrow, text}, "map");
  ASSERT_EQ(array.markers.size(), 3u);
  EXPECT_EQ(array.markers[0].action, visualization_msgs::Marker::DELETEALL);
  const auto& a = array.markers[1];
  EXPECT_EQ(a.header.frame_id, "map");
  EXPECT_EQ(a.type, visualization_msgs::Marker::ARROW);
  EXPECT_EQ(a.action, visualization_msgs::Marker::ADD);
  EXPECT_EQ(a.ns, "negotiations");
  EXPECT_EQ(a.id, 3);
  ASSERT_EQ(a.points.size(), 2u);
  EXPECT_EQ(a.points[1].y, 5.0);
  EXPECT_EQ(a.scale.z, 1.5);
  EXPECT_FLOAT_EQ(a.color.g, 0.5f);
  EXPECT_EQ(a.pose.orientation.w, 1.0);
  const auto& t = array.markers[2];
  EXPECT_EQ(t.type, visualization_msgs::Marker::TEXT_VIEW_FACING);
  EXPECT_EQ(t.text, "planner: idle");
  EXPECT_EQ(t.pose.position.z, 9.0);
}

TEST(MarkerConversion, EveryShapeHasItsMarkerType) {
  using glocal_viz::Shape;
  using visualization_msgs::Marker;
  const std::pair<Shape, int> table[] = {{Shape::Sphere, Marker::SPHERE},       {Shape::Cube, Marker::CUBE},
                                         {Shape::Cylinder, Marker::CYLINDER},   {Shape::LineStrip, Marker::LINE_STRIP},
                                         {Shape::LineList, Marker::LINE_LIST}, {Shape::Arrow, Marker::ARROW},
                                         {Shape::Text, Marker::TEXT_VIEW_FACING}};
  for (const auto& [shape, type] : table) {
    glocal_viz::MarkerSpec s;
    s.shape = shape;
    EXPECT_EQ(glocal_viz::toMarkerArray({s}, "map").markers[1].type, type);
  }
}

TEST(MarkerConversion, WorldStateMessageBecomesWorldView) {
  glocal_msgs::WorldState msg;
  msg.tick = 12;
  glocal_msgs::AgentState a;
  a.agent = "agent_4";
  a.x = 1.5;
  a.y = -2;
  a.state = glocal_msgs::AgentState::BROKEN;
  a.allocated_tasks = {"t3", "t9"};
  a.lost_capabilities = {"sonar"};
  msg.agents.push_back(a);
  msg.completed_tasks = {"t1"};
  msg.broken_agents = {"agent_4"};
  msg.replan_pending = true;
  msg.replan_requested_tick = 11;
  const glocal_viz::WorldView w = glocal_viz::worldFromMsg(msg);
  EXPECT_EQ(w.tick, 12u);
  ASSERT_EQ(w.agents.size(), 1u);
  EXPECT_EQ(w.agents[0].mode, glocal_viz::AgentMode::Broken);
  EXPECT_EQ(w.agents[0].position.y, -2.0);
  EXPECT_EQ(w.agents[0].route, (std::vector<std::string>{"t3", "t9"}));
  EXPECT_EQ(w.agents[0].lost_capabilities, std::vector<std::string>{"sonar"});
  EXPECT_EQ(w.completed_tasks, std::vector<std::string>{"t1"});
  EXPECT_TRUE(w.replan_pending);
  EXPECT_EQ(w.replan_requested_tick, 11u);
}

}  // namespace
