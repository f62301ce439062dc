#include "glocal_clock/tick_barrier.h"

#include <algorithm>
#include <stdexcept>

namespace glocal_clock {

TickBarrier::TickBarrier(const std::string& leader, const std::vector<std::string>& agents,
                         const std::vector<std::string>& observers, Holds holds)
    : leader_(leader),
      holds_(holds),
      participants_(agents.begin(), agents.end()),
      observers_(observers.begin(), observers.end()) {
  if (leader_.empty()) throw std::invalid_argument("tick barrier needs a leader");
  if (participants_.size() != agents.size() || participants_.count(leader_)) {
    throw std::invalid_argument("duplicate barrier participant");
  }
  participants_.insert(leader_);
  if (observers_.size() != observers.size()) throw std::invalid_argument("duplicate barrier observer");
  for (const auto& o : observers_) {
    if (participants_.count(o)) throw std::invalid_argument("observer '" + o + "' is a participant");
  }
}

bool TickBarrier::allReady() const {
  return std::includes(done_.begin(), done_.end(), participants_.begin(), participants_.end()) &&
         observers_ready_.size() == observers_.size();
}

TickBarrier::Result TickBarrier::ready(const std::string& participant) {
  if (started_) return Result::Ignored;
  if (participants_.count(participant)) done_.insert(participant);
  else if (observers_.count(participant)) observers_ready_.insert(participant);
  else return Result::Ignored;
  return allReady() ? Result::Complete : Result::Waiting;
}

void TickBarrier::start() {
  started_ = true;
  tick_ = 0;
  done_.clear();
  leader_done_ = false;
  awaited_.clear();
}

TickBarrier::Result TickBarrier::resume(std::uint32_t tick, const std::vector<std::string>& awaited) {
  start();
  tick_ = tick;
  return report(leader_, tick, false, awaited);
}

TickBarrier::Result TickBarrier::report(const std::string& participant, std::uint32_t tick, bool leaving,
                                        const std::vector<std::string>& awaited) {
  if (!participants_.count(participant)) return Result::Ignored;
  if (leaving && participant == leader_) return Result::Ignored;
  if (!started_) {
    // Dead before tick 0: tick 0 no longer waits for its READY.
    if (!leaving) return Result::Ignored;
    participants_.erase(participant);
    done_.erase(participant);
    return allReady() ? Result::Complete : Result::Waiting;
  }
  if (leaving) {
    // Whatever tick it is in: a participant that dies is reported gone by the environment,
    // possibly after it already reported the current tick, or while the clock waits for it.
    participants_.erase(participant);
    done_.erase(participant);
    awaited_.erase(participant);
  } else if (tick != tick_) {
    return Result::Ignored;
  } else if (participant == leader_) {
    if (leader_done_) return Result::Ignored;
    leader_done_ = true;
    if (holds_ == Holds::LeaderOnly) return closeIfDone();
    for (const auto& a : awaited) {
      if (participants_.count(a) && a != leader_) awaited_.insert(a);
    }
  } else {
    if (done_.count(participant)) return Result::Ignored;
    done_.insert(participant);
  }
  return closeIfDone();
}

TickBarrier::Result TickBarrier::closeIfDone() {
  if (!leader_done_ || !std::includes(done_.begin(), done_.end(), awaited_.begin(), awaited_.end())) {
    return Result::Waiting;
  }
  done_.clear();
  awaited_.clear();
  leader_done_ = false;
  ++tick_;
  return Result::Complete;
}

std::set<std::string> TickBarrier::outstanding() const {
  std::set<std::string> out;
  if (!started_) {
    for (const auto& p : participants_) {
      if (!done_.count(p)) out.insert(p);
    }
    for (const auto& o : observers_) {
      if (!observers_ready_.count(o)) out.insert(o);
    }
    return out;
  }
  if (!leader_done_) out.insert(leader_);
  for (const auto& a : awaited_) {
    if (!done_.count(a)) out.insert(a);
  }
  return out;
}

}  // namespace glocal_clock
