#pragma once
// What RViz shows of a mission (docs/running.md, "Watching a mission", ROS-free: the latest world state
// and the open negotiations, turned into a list of markers. The viz node feeds it the system's
// own topics and converts the markers to visualization_msgs; nothing else drives it, so a
// replayed bag shows what the live run showed.
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "glocal_core/mission.h"

namespace glocal_viz {

// An agent's mode, as AgentState's constants.
enum class AgentMode : std::uint8_t { Idle = 0, Interact = 1, Execute = 2, InteractExecute = 3, Broken = 4 };
const char* name(AgentMode mode);

struct AgentView {
  std::string name;
  glocal::Vec2 position;                   // [m]
  AgentMode mode = AgentMode::Idle;
  std::vector<std::string> route;          // tasks still to do, in order (current first)
  std::vector<std::string> lost_capabilities;
};

struct WorldView {
  std::uint32_t tick = 0;
  std::vector<AgentView> agents;
  std::vector<std::string> completed_tasks;
  std::vector<std::string> broken_agents;
  bool replan_pending = false;
  std::uint32_t replan_requested_tick = 0;
};

struct Rgba {
  float r = 1, g = 1, b = 1, a = 1;
};
struct Point {
  double x = 0, y = 0, z = 0;
};
enum class Shape { Sphere, Cube, Cylinder, LineStrip, LineList, Arrow, Text };

// One marker, in the terms of visualization_msgs/Marker (namespace + id identify it).
struct MarkerSpec {
  std::string ns;
  int id = 0;
  Shape shape = Shape::Sphere;
  Point position;            // centre (shapes, text); lines and arrows use points
  Point scale;               // shapes: size [m]; lines: x = width; arrows: shaft, head width, head length; text: z = height
  Rgba color;
  std::vector<Point> points;
  std::string text;
};

// Marker namespaces, one per kind of thing shown.
namespace ns {
constexpr const char* kAgents = "agents";
constexpr const char* kLabels = "agent_labels";
constexpr const char* kFailed = "failed";
constexpr const char* kTasks = "tasks";
constexpr const char* kRoutes = "routes";
constexpr const char* kNegotiations = "negotiations";
constexpr const char* kStatus = "status";
}  // namespace ns

class MissionView {
 public:
  explicit MissionView(glocal::Mission mission);

  // The world state of a tick: agents, routes, done tasks, failures, the planner's state. It
  // also closes every negotiation of an earlier tick: the negotiations of tick t (help requests
  // with tick t, e.g. of a failure announced at t) run after world state t and before t + 1.
  void onWorld(const WorldView& world);
  // Negotiation events, keyed by (requester, request id).
  void onHelpRequest(const std::string& requester, std::uint64_t request_id, const std::string& task, std::uint32_t tick);
  // Only capable helpers (willingness >= 0) get an arrow.
  void onReply(const std::string& requester, std::uint64_t request_id, const std::string& responder,
               const std::string& task, double willingness, std::uint32_t tick);
  void onAllocation(const std::string& negotiator, std::uint64_t request_id, std::uint32_t tick);
  // What the failure notice says of a failure ("injected", "crash", "hang"), shown on the label.
  void onFailure(const std::string& agent, const std::string& cause, const std::string& kind);

  std::vector<MarkerSpec> markers() const;

  // Sizes follow the mission's extent so that any mission reads at the same zoom.
  double unit() const { return unit_; }
  // Colours: one per agent (mission order), one per capability (mission order).
  Rgba agentColor(int agent) const;
  Rgba capabilityColor(int capability) const;
  // Shapes by capability, in turn: cube, sphere, cylinder.
  Shape capabilityShape(int capability) const;
  std::set<std::string> negotiatedTasks() const;

 private:
  struct Negotiation {
    std::string task;
    std::uint32_t tick = 0;
    std::set<std::string> helpers;
  };
  glocal::Vec2 agentPosition(const std::string& agent) const;
  // The parts of markers(), in drawing order.
  void addTasks(std::vector<MarkerSpec>& out, const std::set<std::string>& done,
                const std::set<std::string>& negotiated) const;
  void addAgents(std::vector<MarkerSpec>& out, const std::set<std::string>& broken) const;
  MarkerSpec agentLabel(const AgentView& agent, int index, bool failed) const;
  void addRoute(std::vector<MarkerSpec>& out, const AgentView& agent, int index) const;
  void addNegotiations(std::vector<MarkerSpec>& out) const;
  void addStatus(std::vector<MarkerSpec>& out, std::size_t failed, std::size_t done) const;
  // The open negotiation of (requester, id), opened now if need be; null when it is over.
  Negotiation* negotiation(const std::string& requester, std::uint64_t request_id, const std::string& task,
                           std::uint32_t tick);
  glocal::Mission mission_;
  double unit_ = 1.0;
  glocal::Vec2 corner_;  // above the middle of the mission area, where the status text goes
  bool have_world_ = false;
  WorldView world_;
  std::map<std::string, std::string> failure_text_;  // agent -> "crash", "partial: sonar", ...
  std::map<std::pair<std::string, std::uint64_t>, Negotiation> open_;
  std::map<std::pair<std::string, std::uint64_t>, std::uint32_t> closed_;  // outcome seen, by tick
};

}  // namespace glocal_viz
