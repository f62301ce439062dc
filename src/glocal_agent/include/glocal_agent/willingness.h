#pragma once
// Willingness to interact (paper section IV.B, eqs. 2-4) and the negotiation decision
// (section IV.C): replies with negative willingness are ignored, the highest w + u wins.
#include <optional>
#include <string>
#include <vector>

#include "glocal_core/mission.h"
#include "glocal_core/run_config.h"

namespace glocal_agent {

// Distances below this count as this [m], so an agent standing on a task gets a large but finite
// utility 1/d.
constexpr double kMinUtilityDistance_m = 1e-3;

// w_i(t): the agent's general disposition in [-1, 1] (the paper studies only the task utility
// and keeps it at 0, neutral); an agent without the capability the task needs is unwilling (-1).
double willingness(glocal::CapabilityMask capabilities, int task_capability, double disposition = 0.0);

// u = 1/d, d = min distance from the task to the agent's location and to each of its allocated
// tasks (eqs. 2, 3); on a mission map (`map` not null) distances along its free paths (travel.h).
double utility(const glocal::Vec2& agent, const std::vector<glocal::Vec2>& allocated, const glocal::Vec2& task,
               const glocal::GridTravel* map = nullptr);

struct Reply {
  std::string agent;
  double willingness = 0.0;
  double utility = 0.0;
  double value() const { return willingness + utility; }  // eq. 4
};

// The winner among the replies (the negotiator's own reply included when it is capable): negative
// willingness is dropped, then the highest value wins, ties to the smaller agent name so the
// decision does not depend on reply order. Empty when nobody is left: the negotiation failed.
std::optional<Reply> chooseWinner(const std::vector<Reply>& replies);

// How long a negotiator waits for replies (`agent/reply_policy`).
using glocal::ReplyPolicy;

// True when the negotiator may stop waiting, given how many replies it has and expects.
bool enoughReplies(ReplyPolicy policy, std::size_t received, std::size_t expected);

}  // namespace glocal_agent
