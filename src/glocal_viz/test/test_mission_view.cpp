// MissionView: what RViz shows, checked against a mission worked out by hand.
#include <gtest/gtest.h>

#include <algorithm>

#include "glocal_viz/mission_view.h"

namespace {

using glocal_viz::AgentMode;
using glocal_viz::MarkerSpec;
using glocal_viz::MissionView;
using glocal_viz::Shape;
using glocal_viz::WorldView;

// Two agents at (0,0) and (60,0); three tasks at (0,30), (30,60), (60,60): the extent is 60 m,
// so the unit (1/60 of it) is 1 m.
glocal::Mission handMission() {
  glocal::Mission m;
  m.name = "hand";
  m.capabilities = {"camera", "gripper"};
  m.agents = {{"agent_0", {0, 0}, 0b11}, {"agent_1", {60, 0}, 0b10}};
  m.tasks = {{"t0", {0, 30}, 0, 5}, {"t1", {30, 60}, 1, 5}, {"t2", {60, 60}, 1, 5}};
  return m;
}

std::vector<MarkerSpec> inNs(const std::vector<MarkerSpec>& all, const std::string& ns) {
  std::vector<MarkerSpec> out;
  std::copy_if(all.begin(), all.end(), std::back_inserter(out), [&](const MarkerSpec& m) { return m.ns == ns; });
  return out;
}

const MarkerSpec& one(const std::vector<MarkerSpec>& all, const std::string& ns, int id) {
  for (const auto& m : all) {
    if (m.ns == ns && m.id == id) return m;
  }
  throw std::runtime_error("no marker " + ns + "/" + std::to_string(id));
}

WorldView midMission() {
  WorldView w;
  w.tick = 4;
  w.agents = {{"agent_0", {10, 0}, AgentMode::Execute, {"t1", "t2"}, {}}, {"agent_1", {60, 0}, AgentMode::Broken, {}, {}}};
  w.completed_tasks = {"t0"};
  w.broken_agents = {"agent_1"};
  w.replan_pending = true;
  w.replan_requested_tick = 3;
  return w;
}

TEST(MissionView, BeforeAnyWorldStateEveryAgentIsAtItsStart) {
  MissionView view(handMission());
  EXPECT_DOUBLE_EQ(view.unit(), 1.0);
  const auto m = view.markers();
  // 3 tasks + 2 agents + 2 labels + 2 status lines; nothing failed, no routes, no arrows.
  EXPECT_EQ(m.size(), 9u);
  EXPECT_EQ(inNs(m, "tasks").size(), 3u);
  EXPECT_EQ(inNs(m, "agents").size(), 2u);
  EXPECT_EQ(inNs(m, "routes").size(), 0u);
  EXPECT_EQ(one(m, "agents", 1).position.x, 60.0);
  EXPECT_EQ(one(m, "agent_labels", 0).text, "agent_0 \xC2\xB7 idle");
  // RViz sizes text by scale.z alone (2 units, 2 m here); a zero height draws nothing.
  EXPECT_EQ(one(m, "agent_labels", 0).scale.z, 2.0);
  EXPECT_EQ(one(m, "agent_labels", 1).position.z, 3.0);
  EXPECT_EQ(one(m, "status", 0).text, "hand \xC2\xB7 waiting for the first world state");
  EXPECT_EQ(one(m, "status", 1).text, "planner: idle");
  // The two status lines are centred over the mission (x from 0 to 60) and stand above it (y up
  // to 60), the planner line under the tick line.
  EXPECT_EQ(one(m, "status", 0).position.x, 30.0);
  EXPECT_EQ(one(m, "status", 1).position.x, 30.0);
  EXPECT_GT(one(m, "status", 1).position.y, 60.0 + 1.0);
  EXPECT_GT(one(m, "status", 0).position.y, one(m, "status", 1).position.y);
}

// Text is centred on its position and scale.z high. The status lines stand above the mission
// clear of everything in it: the planner line's lower edge above the upper edge of the label of an
// agent on the top edge, the tick line above the planner line.
TEST(MissionView, TheStatusLinesClearTheLabelOfAnAgentOnTheTopEdge) {
  glocal::Mission mission = handMission();
  mission.agents[1].position = {30, 60};  // the top edge, under the status lines
  const auto m = MissionView(mission).markers();
  const auto& tick = one(m, "status", 0);
  const auto& planner = one(m, "status", 1);
  const auto& label = one(m, "agent_labels", 1);
  EXPECT_EQ(one(m, "agents", 1).position.y, 60.0);
  EXPECT_GE(planner.position.y - planner.scale.z / 2, label.position.y + label.scale.z / 2);
  EXPECT_GE(tick.position.y - tick.scale.z / 2, planner.position.y + planner.scale.z / 2 - 1e-9);
}

TEST(MissionView, TasksTakeShapeAndColourFromTheirCapability) {
  MissionView view(handMission());
  const auto m = view.markers();
  EXPECT_EQ(one(m, "tasks", 0).shape, Shape::Cube);    // camera
  EXPECT_EQ(one(m, "tasks", 1).shape, Shape::Sphere);  // gripper
  EXPECT_EQ(one(m, "tasks", 2).shape, Shape::Sphere);
  EXPECT_EQ(one(m, "tasks", 1).color.r, one(m, "tasks", 2).color.r);
  EXPECT_NE(one(m, "tasks", 0).color.r, one(m, "tasks", 1).color.r);
  EXPECT_EQ(one(m, "tasks", 2).position.x, 60.0);
  EXPECT_EQ(one(m, "tasks", 2).position.y, 60.0);
}

TEST(MissionView, WorldStateShowsRoutesDoneTasksFailuresAndThePlanner) {
  MissionView view(handMission());
  view.onFailure("agent_1", "crash", "full");
  view.onWorld(midMission());
  const auto m = view.markers();
  // 3 tasks + 2 agents + 1 failed mark + 2 labels + 1 route + 2 status lines.
  EXPECT_EQ(m.size(), 11u);
  EXPECT_FLOAT_EQ(one(m, "tasks", 0).color.a, 0.15f);  // done: dimmed
  EXPECT_FLOAT_EQ(one(m, "tasks", 1).color.a, 1.0f);
  // The failed agent: grey body, a red cross of two lines centred on it, a FAILED label.
  const MarkerSpec& body = one(m, "agents", 1);
  EXPECT_FLOAT_EQ(body.color.r, 0.25f);
  const MarkerSpec& cross = one(m, "failed", 1);
  EXPECT_EQ(cross.shape, Shape::LineList);
  ASSERT_EQ(cross.points.size(), 4u);
  EXPECT_DOUBLE_EQ(cross.points[0].x + cross.points[1].x, 2 * 60.0);
  EXPECT_EQ(one(m, "agent_labels", 1).text, "agent_1 \xC2\xB7 FAILED (crash)");
  EXPECT_EQ(one(m, "agent_labels", 0).text, "agent_0 \xC2\xB7 execute");
  // agent_0's remaining route: where it is, then t1, then t2.
  const MarkerSpec& route = one(m, "routes", 0);
  ASSERT_EQ(route.points.size(), 3u);
  EXPECT_EQ(route.points[0].x, 10.0);
  EXPECT_EQ(route.points[1].x, 30.0);
  EXPECT_EQ(route.points[1].y, 60.0);
  EXPECT_EQ(route.points[2].x, 60.0);
  EXPECT_EQ(one(m, "agents", 0).position.x, 10.0);
  EXPECT_EQ(one(m, "status", 0).text, "hand \xC2\xB7 tick 4 \xC2\xB7 1 failed \xC2\xB7 1/3 tasks done");
  EXPECT_EQ(one(m, "status", 1).text, "planner: planning (requested at tick 3)");
}

TEST(MissionView, OpenNegotiationHighlightsItsTaskAndPointsAtEachCapableHelper) {
  glocal::Mission mission = handMission();
  mission.agents.push_back({"agent_2", {0, 60}, 0b01});
  MissionView view(mission);
  WorldView w = midMission();
  w.agents.push_back({"agent_2", {0, 60}, AgentMode::Idle, {}, {}});
  view.onWorld(w);
  view.onHelpRequest("agent_0", 7, "t2", 4);  // negotiated after world state 4 (as a failure of tick 4)
  view.onReply("agent_0", 7, "agent_2", "t2", -1.0, 4);  // cannot do t2 (gripper): no arrow
  view.onReply("agent_0", 7, "agent_1", "t2", 0.0, 4);
  view.onReply("agent_0", 7, "agent_0", "t2", 0.0, 4);   // its own reply: no arrow to itself
  auto m = view.markers();
  EXPECT_EQ(view.negotiatedTasks(), std::set<std::string>{"t2"});
  const MarkerSpec& task = one(m, "tasks", 2);
  EXPECT_FLOAT_EQ(task.color.r, 1.0f);
  EXPECT_FLOAT_EQ(task.color.g, 0.85f);
  EXPECT_DOUBLE_EQ(task.scale.x, 2.2);
  const auto arrows = inNs(m, "negotiations");
  ASSERT_EQ(arrows.size(), 1u);
  EXPECT_EQ(arrows[0].shape, Shape::Arrow);
  ASSERT_EQ(arrows[0].points.size(), 2u);
  EXPECT_EQ(arrows[0].points[0].x, 10.0);  // from the negotiator (agent_0, at 10,0)
  EXPECT_EQ(arrows[0].points[1].x, 60.0);  // to the helper (agent_1, at 60,0)
  // The outcome closes it.
  view.onAllocation("agent_0", 7, 4);
  m = view.markers();
  EXPECT_TRUE(inNs(m, "negotiations").empty());
  EXPECT_DOUBLE_EQ(one(m, "tasks", 2).scale.x, 1.2);
}

TEST(MissionView, TheNextTicksWorldStateClosesANegotiation) {
  MissionView view(handMission());
  view.onWorld(midMission());           // tick 4
  view.onHelpRequest("agent_0", 1, "t1", 4);
  view.onReply("agent_0", 1, "agent_1", "t1", 0.5, 4);
  EXPECT_EQ(inNs(view.markers(), "negotiations").size(), 1u);
  view.onWorld(midMission());           // world state 4 again (a resend): still open
  EXPECT_EQ(inNs(view.markers(), "negotiations").size(), 1u);
  WorldView next = midMission();
  next.tick = 5;                        // the negotiator died before its outcome: tick 5 closed anyway
  view.onWorld(next);
  EXPECT_TRUE(inNs(view.markers(), "negotiations").empty());
  view.onHelpRequest("agent_0", 2, "t1", 4);  // late: tick 4 is over
  EXPECT_TRUE(view.negotiatedTasks().empty());
}

// A bag replays the messages of one simulated second in any order.
TEST(MissionView, RepliesAndOutcomeOutOfOrderStillShowOneNegotiationThenNone) {
  MissionView view(handMission());
  view.onWorld(midMission());
  view.onReply("agent_0", 3, "agent_1", "t2", 0.0, 4);  // before its request
  EXPECT_EQ(view.negotiatedTasks(), std::set<std::string>{"t2"});
  EXPECT_EQ(inNs(view.markers(), "negotiations").size(), 1u);
  view.onHelpRequest("agent_0", 3, "t2", 4);
  EXPECT_EQ(inNs(view.markers(), "negotiations").size(), 1u);  // the same negotiation, not a second
  view.onAllocation("agent_0", 4, 4);                   // another request's outcome before its request
  view.onHelpRequest("agent_0", 4, "t1", 4);
  view.onReply("agent_0", 4, "agent_1", "t1", 0.0, 4);
  EXPECT_EQ(view.negotiatedTasks(), std::set<std::string>{"t2"});  // request 4 is over: not reopened
}

TEST(MissionView, PartialFailureIsOnTheLabelNotACross) {
  MissionView view(handMission());
  WorldView w = midMission();
  w.broken_agents.clear();
  w.agents[1].mode = AgentMode::Idle;
  w.agents[1].lost_capabilities = {"gripper"};
  view.onFailure("agent_1", "injected", "partial");
  view.onWorld(w);
  const auto m = view.markers();
  EXPECT_TRUE(inNs(m, "failed").empty());
  EXPECT_EQ(one(m, "agent_labels", 1).text, "agent_1 \xC2\xB7 idle \xC2\xB7 lost gripper");
}

}  // namespace
