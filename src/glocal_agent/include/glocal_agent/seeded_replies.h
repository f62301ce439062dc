#pragma once
// reply_policy first_seeded (config/agent.yaml): a reproducible model of the paper's
// first-replies race. Each reply is given an arrival delay, uniform in [0, delay_s), drawn from
// (run seed, tick, task, responder) alone — not from the order replies really came in — and the
// negotiator is taken to check every check_s: it keeps the replies that had arrived at the first
// check that finds any. Same inputs, same replies, through ROS and glocal_sim alike. The
// negotiator's own reply is one of them (with its own delay): otherwise what is seen would depend
// on which survivor happened to win the task's lock.
#include <cstdint>
#include <string>
#include <vector>

#include "glocal_agent/willingness.h"

namespace glocal_agent {

// The modelled arrival delay of `responder`'s reply to the help request for `task` at `tick` [s].
double seededReplyDelay_s(std::uint64_t seed, std::uint32_t tick, int task, const std::string& responder, double delay_s);

// The replies (all of them, in any order) the first check finds, in the order they arrived.
std::vector<Reply> firstSeededReplies(const std::vector<Reply>& replies, std::uint64_t seed, std::uint32_t tick,
                                      int task, double delay_s, double check_s);

}  // namespace glocal_agent
