#pragma once
// glocal_msgs <-> the agent's core types (names in messages, indices in the core), for the agent
// node. Conversions only: no rule lives here.
#include <glocal_msgs/AgentState.h>
#include <glocal_msgs/AssignTask.h>
#include <glocal_msgs/HelpRequest.h>
#include <glocal_msgs/LockPlanner.h>
#include <glocal_msgs/LockTask.h>
#include <glocal_msgs/NotifyFailure.h>
#include <glocal_msgs/Plan.h>
#include <glocal_msgs/TaskAllocation.h>
#include <glocal_msgs/WillingnessReply.h>
#include <glocal_msgs/WorldState.h>
#include <glocal_msgs/WorldUpdate.h>

#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "glocal_agent/agent_session.h"
#include "glocal_core/mission.h"

namespace glocal_agent {

// The services `agent` waits for before READY: the environment's and planner's, and every peer's
// assign_task but its own and those of the peers in `gone` (died before tick 0). Peers in the
// same process (`share_process`) advertised before it took its first tick: none is looked up
// (at 1000 agents the census of n^2 services kept the master busy for minutes).
std::vector<std::string> readinessServices(const glocal::Mission& mission, const std::string& agent,
                                           const std::set<std::string>& gone, bool share_process);

// Throws on an unknown task or capability name (agents not in the mission are skipped).
WorldView worldFromMsg(const glocal::Mission& mission, const glocal_msgs::WorldState& msg);
// A world update with its names turned into indices: what applying it needs of the message.
struct DecodedUpdate {
  struct Entry {  // a changed agent's entry
    int agent = -1;
    std::vector<int> allocated;
    bool broken = false;
    glocal::Vec2 position;
    glocal::CapabilityMask lost = 0;
  };
  std::uint32_t tick = 0;
  bool keyframe = false;
  bool replan_pending = false;
  std::uint32_t replan_requested_tick = 0;
  std::vector<std::pair<std::uint32_t, glocal::Vec2>> progressed;  // agents that only moved, and where to
  std::vector<Entry> changed;                                      // agents not in the mission left out
  std::vector<int> completed;                                      // tasks completed since the base
};
// Throws like applyWorldUpdate on what is wrong in the message itself.
DecodedUpdate decodeWorldUpdate(const glocal::Mission& mission, const glocal_msgs::WorldUpdate& update);
// applyWorldUpdate of a decoded update; throws on a delta whose base `world` cannot be (another
// mission's, or none).
void applyDecodedUpdate(const glocal::Mission& mission, WorldView& world, const DecodedUpdate& update);
// The world an update brings (docs/design.md, "World state updates"), in place: `world` holds the
// update's base (anything for a keyframe). Equal to worldFromMsg of the world state the update
// brings. Throws like worldFromMsg, and on a delta whose base `world` cannot be; the update is
// decoded before anything is applied, so `world` is then unchanged.
void applyWorldUpdate(const glocal::Mission& mission, WorldView& world, const glocal_msgs::WorldUpdate& update);
// Agent `self`'s part of a plan; throws on unknown names.
PlanView planFromMsg(const glocal::Mission& mission, int self, const glocal_msgs::Plan& msg);
glocal_msgs::AgentState stateToMsg(const glocal::Mission& mission, const std::string& agent, const StateReport& s);
// Nothing (and `error` set) when the request names an agent, capability or task the mission does
// not have. kind "allocation": a round over the named tasks, nobody failed.
std::optional<Notice> noticeFromRequest(const glocal::Mission& mission, const glocal_msgs::NotifyFailure::Request& req,
                                        std::string& error);
glocal_msgs::HelpRequest helpRequestMsg(const glocal::Mission& mission, const std::string& requester, int task,
                                        std::uint64_t request_id, std::uint32_t tick);
glocal_msgs::TaskAllocation allocationMsg(const glocal::Mission& mission, const std::string& negotiator, int task,
                                          std::uint64_t request_id, std::uint32_t tick,
                                          const std::optional<Reply>& winner);

// The task a help request is for, or nothing when its requester or task is not in the mission.
std::optional<int> helpTask(const glocal::Mission& mission, const glocal_msgs::HelpRequest& request);
// Calls this agent makes: task and planner locks (acquire or release), and the award of a task.
glocal_msgs::LockTask lockTaskCall(const glocal::Mission& mission, const std::string& agent, int task);
glocal_msgs::LockPlanner lockPlannerCall(const std::string& agent, bool acquire);
glocal_msgs::AssignTask assignCall(const glocal::Mission& mission, const std::string& negotiator, int task,
                                   std::uint64_t request_id, std::uint32_t tick);
// This agent's (`responder`) reply to a help request.
glocal_msgs::WillingnessReply replyMsg(const glocal_msgs::HelpRequest& request, const std::string& responder,
                                       const Reply& reply);
// A reply to `requester`'s request, or nothing when it comes from no other agent of the mission or
// carries a willingness outside [-1, 1] or a utility that is negative or not finite.
std::optional<Reply> replyFromMsg(const glocal::Mission& mission, const std::string& requester,
                                  const glocal_msgs::WillingnessReply& msg);

}  // namespace glocal_agent
