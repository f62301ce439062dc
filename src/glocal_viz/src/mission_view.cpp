#include "glocal_viz/mission_view.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "glocal_core/travel.h"

namespace glocal_viz {

namespace {
// Agents: matplotlib's tab10 with indigo for its grey, which would read like a failed agent's dark
// grey (also the timeline's, scripts/plot_run.py).
const Rgba kAgentPalette[] = {{0.122f, 0.467f, 0.706f, 1}, {1.000f, 0.498f, 0.055f, 1}, {0.173f, 0.627f, 0.173f, 1},
                              {0.839f, 0.153f, 0.157f, 1}, {0.580f, 0.404f, 0.741f, 1}, {0.549f, 0.337f, 0.294f, 1},
                              {0.890f, 0.467f, 0.761f, 1}, {0.224f, 0.231f, 0.475f, 1}, {0.737f, 0.741f, 0.133f, 1},
                              {0.090f, 0.745f, 0.812f, 1}};
// Capabilities: muted colours, apart from the agents' and from the highlight.
const Rgba kCapabilityPalette[] = {{0.40f, 0.76f, 0.65f, 1}, {0.55f, 0.63f, 0.80f, 1}, {0.91f, 0.54f, 0.76f, 1},
                                   {0.65f, 0.85f, 0.33f, 1}, {0.90f, 0.77f, 0.58f, 1}, {0.70f, 0.70f, 0.70f, 1}};
const Shape kCapabilityShapes[] = {Shape::Cube, Shape::Sphere, Shape::Cylinder};
const Rgba kBroken{0.25f, 0.25f, 0.25f, 1};
const Rgba kFailedMark{0.95f, 0.05f, 0.05f, 1};
const Rgba kHighlight{1.0f, 0.85f, 0.0f, 1};
const Rgba kArrow{1.0f, 0.45f, 0.0f, 1};
const Rgba kIdle{0.30f, 0.85f, 0.30f, 1};
const Rgba kPlanning{1.0f, 0.30f, 0.25f, 1};
const Rgba kText{0.95f, 0.95f, 0.95f, 1};
constexpr double kDoneAlpha = 0.15;

template <typename T, std::size_t N>
const T& cycle(const T (&table)[N], int i) {
  return table[static_cast<std::size_t>(std::max(i, 0)) % N];
}
}  // namespace

const char* name(AgentMode mode) {
  switch (mode) {
    case AgentMode::Idle: return "idle";
    case AgentMode::Interact: return "interact";
    case AgentMode::Execute: return "execute";
    case AgentMode::InteractExecute: return "interact & execute";
    case AgentMode::Broken: return "broken";
  }
  return "?";
}

MissionView::MissionView(glocal::Mission mission) : mission_(std::move(mission)) {
  double lo_x = INFINITY, lo_y = INFINITY, hi_x = -INFINITY, hi_y = -INFINITY;
  auto grow = [&](const glocal::Vec2& p) {
    lo_x = std::min(lo_x, p.x), lo_y = std::min(lo_y, p.y), hi_x = std::max(hi_x, p.x), hi_y = std::max(hi_y, p.y);
  };
  for (const auto& a : mission_.agents) grow(a.position);
  for (const auto& t : mission_.tasks) grow(t.position);
  if (!std::isfinite(lo_x)) lo_x = lo_y = hi_x = hi_y = 0;
  // 1/60 of the mission's extent: a 1000 m area gives 17 m task markers, legible when zoomed out.
  unit_ = std::max(std::max(hi_x - lo_x, hi_y - lo_y) / 60.0, 0.05);
  // Text is centred on its position. The planner line (3 units high, 3.2 under the tick line)
  // must clear the label of an agent on the top edge (2 units high, 2.8 above the agent):
  // y - 3.2 - 1.5 >= hi_y + 2.8 + 1.0, so y >= hi_y + 8.5 units.
  corner_ = {(lo_x + hi_x) / 2, hi_y + 9 * unit_};
  // Before the first world state: every agent at its start, idle.
  for (const auto& a : mission_.agents) world_.agents.push_back({a.name, a.position, AgentMode::Idle, {}, {}});
}

void MissionView::onWorld(const WorldView& world) {
  world_ = world;
  have_world_ = true;
  for (auto it = open_.begin(); it != open_.end();) {
    it = it->second.tick < world.tick ? open_.erase(it) : std::next(it);
  }
  for (auto it = closed_.begin(); it != closed_.end();) {
    it = it->second < world.tick ? closed_.erase(it) : std::next(it);
  }
}

// Live, a request comes before its replies and its outcome; a bag stamps all three with the
// same simulated second and may replay them in any order. So any of them opens the
// negotiation, and the outcome closes it for good.
MissionView::Negotiation* MissionView::negotiation(const std::string& requester, std::uint64_t request_id,
                                                   const std::string& task, std::uint32_t tick) {
  const std::pair<std::string, std::uint64_t> key{requester, request_id};
  // A world state of a later tick is in: the negotiation is already over (a late message).
  if ((have_world_ && tick < world_.tick) || closed_.count(key)) return nullptr;
  Negotiation& n = open_[key];
  if (n.task.empty()) n = {task, tick, n.helpers};
  return &n;
}

void MissionView::onHelpRequest(const std::string& requester, std::uint64_t request_id, const std::string& task,
                                std::uint32_t tick) {
  negotiation(requester, request_id, task, tick);
}

void MissionView::onReply(const std::string& requester, std::uint64_t request_id, const std::string& responder,
                          const std::string& task, double willingness, std::uint32_t tick) {
  Negotiation* n = negotiation(requester, request_id, task, tick);
  if (!n || willingness < 0 || responder == requester) return;
  n->helpers.insert(responder);
}

void MissionView::onAllocation(const std::string& negotiator, std::uint64_t request_id, std::uint32_t tick) {
  open_.erase({negotiator, request_id});
  closed_[{negotiator, request_id}] = tick;
}

void MissionView::onFailure(const std::string& agent, const std::string& cause, const std::string& kind) {
  // A partial failure or a blocked task (motion: navigation) leaves the robot in the mission: say which.
  failure_text_[agent] = kind == "partial" || kind == "blocked" ? kind + ", " + cause : cause;
}

Rgba MissionView::agentColor(int agent) const { return cycle(kAgentPalette, agent); }
Rgba MissionView::capabilityColor(int capability) const { return cycle(kCapabilityPalette, capability); }
Shape MissionView::capabilityShape(int capability) const { return cycle(kCapabilityShapes, capability); }

std::set<std::string> MissionView::negotiatedTasks() const {
  std::set<std::string> out;
  for (const auto& [key, n] : open_) out.insert(n.task);
  return out;
}

glocal::Vec2 MissionView::agentPosition(const std::string& agent) const {
  for (const auto& a : world_.agents) {
    if (a.name == agent) return a.position;
  }
  const int i = mission_.agentIndex(agent);
  return i >= 0 ? mission_.agents[i].position : glocal::Vec2{};
}

// Every task: shape and colour by capability, dimmed once done, large and yellow while negotiated.
void MissionView::addTasks(std::vector<MarkerSpec>& out, const std::set<std::string>& done,
                           const std::set<std::string>& negotiated) const {
  const double u = unit_;
  for (std::size_t t = 0; t < mission_.tasks.size(); ++t) {
    const glocal::Task& task = mission_.tasks[t];
    MarkerSpec m;
    m.ns = ns::kTasks;
    m.id = static_cast<int>(t);
    m.shape = capabilityShape(task.capability);
    m.position = {task.position.x, task.position.y, 0.6 * u};
    m.scale = {1.2 * u, 1.2 * u, 1.2 * u};
    m.color = capabilityColor(task.capability);
    if (negotiated.count(task.name)) {
      m.color = kHighlight;
      m.scale = {2.2 * u, 2.2 * u, 2.2 * u};
    } else if (done.count(task.name)) {
      m.color.a = kDoneAlpha;
    }
    out.push_back(m);
  }
}

// Every agent: its body, a cross once failed, its label and its remaining route.
void MissionView::addAgents(std::vector<MarkerSpec>& out, const std::set<std::string>& broken) const {
  const double u = unit_;
  for (std::size_t a = 0; a < world_.agents.size(); ++a) {
    const AgentView& agent = world_.agents[a];
    const int index = mission_.agentIndex(agent.name);
    if (index < 0) continue;
    const bool failed = agent.mode == AgentMode::Broken || broken.count(agent.name);
    const glocal::Vec2 p = agent.position;
    MarkerSpec body;
    body.ns = ns::kAgents;
    body.id = index;
    body.shape = Shape::Sphere;
    body.position = {p.x, p.y, 1.1 * u};
    body.scale = {2.2 * u, 2.2 * u, 2.2 * u};
    body.color = failed ? kBroken : agentColor(index);
    out.push_back(body);

    if (failed) {
      MarkerSpec cross;
      cross.ns = ns::kFailed;
      cross.id = index;
      cross.shape = Shape::LineList;
      cross.scale = {0.6 * u, 0, 0};
      cross.color = kFailedMark;
      const double r = 2.0 * u, z = 2.4 * u;
      cross.points = {{p.x - r, p.y - r, z}, {p.x + r, p.y + r, z}, {p.x - r, p.y + r, z}, {p.x + r, p.y - r, z}};
      out.push_back(cross);
    }

    out.push_back(agentLabel(agent, index, failed));
    if (!failed) addRoute(out, agent, index);
  }
}

// The agent's name and state ("FAILED (cause)" once failed), and a partial failure's lost capabilities.
MarkerSpec MissionView::agentLabel(const AgentView& agent, int index, bool failed) const {
  const double u = unit_;
  const glocal::Vec2 p = agent.position;
  MarkerSpec label;
  label.ns = ns::kLabels;
  label.id = index;
  label.shape = Shape::Text;
  label.position = {p.x, p.y + 2.8 * u, 3.0 * u};
  label.scale = {0, 0, 2.0 * u};
  label.color = failed ? kFailedMark : kText;
  label.text = agent.name + " \xC2\xB7 ";  // a middle dot
  const auto why = failure_text_.find(agent.name);
  if (failed) {
    label.text += "FAILED" + (why != failure_text_.end() ? " (" + why->second + ")" : std::string());
  } else {
    label.text += name(agent.mode);
  }
  if (!agent.lost_capabilities.empty()) {
    label.text += " \xC2\xB7 lost";
    for (const auto& c : agent.lost_capabilities) label.text += " " + c;
  }
  return label;
}

// A live agent's remaining route: its position, then its tasks in order (none when it has no task).
void MissionView::addRoute(std::vector<MarkerSpec>& out, const AgentView& agent, int index) const {
  const double u = unit_;
  const glocal::Vec2 p = agent.position;
  if (agent.route.empty()) return;
  MarkerSpec route;
  route.ns = ns::kRoutes;
  route.id = index;
  route.shape = Shape::LineStrip;
  route.scale = {0.35 * u, 0, 0};
  route.color = agentColor(index);
  route.color.a = 0.8f;
  std::vector<int> tasks;
  for (const auto& name : agent.route) {
    const int t = mission_.taskIndex(name);
    if (t >= 0) tasks.push_back(t);
  }
  if (mission_.map) {
    // On a map the line follows the free path the robot drives, not straight through the shelves.
    for (const glocal::Vec2& corner : glocal::routeWaypoints(mission_, p, tasks))
      route.points.push_back({corner.x, corner.y, 0.3 * u});
  } else {
    route.points.push_back({p.x, p.y, 0.3 * u});
    for (int t : tasks) route.points.push_back({mission_.tasks[t].position.x, mission_.tasks[t].position.y, 0.3 * u});
  }
  if (route.points.size() >= 2) out.push_back(route);
}

// While a negotiation is open, an arrow from the negotiator to each helper that replied willing.
void MissionView::addNegotiations(std::vector<MarkerSpec>& out) const {
  const double u = unit_;
  int arrow_id = 0;
  for (const auto& [key, negotiation] : open_) {
    const glocal::Vec2 from = agentPosition(key.first);
    for (const auto& helper : negotiation.helpers) {
      const glocal::Vec2 to = agentPosition(helper);
      MarkerSpec arrow;
      arrow.ns = ns::kNegotiations;
      arrow.id = arrow_id++;
      arrow.shape = Shape::Arrow;
      arrow.scale = {0.4 * u, 0.9 * u, 1.5 * u};
      arrow.color = kArrow;
      arrow.points = {{from.x, from.y, 1.6 * u}, {to.x, to.y, 1.6 * u}};
      out.push_back(arrow);
    }
  }
}

// The two status lines above the mission: mission, tick, failures and tasks done; the planner.
void MissionView::addStatus(std::vector<MarkerSpec>& out, std::size_t failed, std::size_t done) const {
  const double u = unit_;
  MarkerSpec tick;
  tick.ns = ns::kStatus;
  tick.id = 0;
  tick.shape = Shape::Text;
  tick.position = {corner_.x, corner_.y, 0};
  tick.scale = {0, 0, 3.0 * u};
  tick.color = kText;
  tick.text = !have_world_ ? mission_.name + " \xC2\xB7 waiting for the first world state"
                           : mission_.name + " \xC2\xB7 tick " + std::to_string(world_.tick) + " \xC2\xB7 " +
                                 std::to_string(failed) + " failed \xC2\xB7 " + std::to_string(done) + "/" +
                                 std::to_string(mission_.tasks.size()) + " tasks done";
  out.push_back(tick);
  MarkerSpec planner = tick;
  planner.id = 1;
  planner.position.y -= 3.2 * u;
  planner.color = world_.replan_pending ? kPlanning : kIdle;
  planner.text = world_.replan_pending
                     ? "planner: planning (requested at tick " + std::to_string(world_.replan_requested_tick) + ")"
                     : std::string("planner: idle");
  out.push_back(planner);
}

std::vector<MarkerSpec> MissionView::markers() const {
  std::vector<MarkerSpec> out;
  const std::set<std::string> done(world_.completed_tasks.begin(), world_.completed_tasks.end());
  const std::set<std::string> broken(world_.broken_agents.begin(), world_.broken_agents.end());
  addTasks(out, done, negotiatedTasks());
  addAgents(out, broken);
  addNegotiations(out);
  addStatus(out, broken.size(), done.size());
  return out;
}

}  // namespace glocal_viz
