#include "glocal_clock/tick_barrier.h"

#include <algorithm>
#include <stdexcept>

namespace glocal_clock {

TickBarrier::TickBarrier(const std::vector<std::string>& participants)
    : participants_(participants.begin(), participants.end()) {
  if (participants_.empty()) throw std::invalid_argument("tick barrier needs at least one participant");
  if (participants_.size() != participants.size()) throw std::invalid_argument("duplicate barrier participant");
}

TickBarrier::Result TickBarrier::ready(const std::string& participant) {
  if (started_ || !participants_.count(participant)) return Result::Ignored;
  done_.insert(participant);
  return done_.size() == participants_.size() ? Result::Complete : Result::Waiting;
}

void TickBarrier::start() {
  started_ = true;
  tick_ = 0;
  done_.clear();
}

TickBarrier::Result TickBarrier::report(const std::string& participant, std::uint32_t tick, bool leaving) {
  if (!started_ || tick != tick_ || !participants_.count(participant) || done_.count(participant)) {
    return Result::Ignored;
  }
  done_.insert(participant);
  if (leaving) {
    participants_.erase(participant);
    done_.erase(participant);
  }
  if (!std::includes(done_.begin(), done_.end(), participants_.begin(), participants_.end())) return Result::Waiting;
  done_.clear();
  ++tick_;
  return Result::Complete;
}

std::set<std::string> TickBarrier::outstanding() const {
  std::set<std::string> out;
  for (const auto& p : participants_) {
    if (!done_.count(p)) out.insert(p);
  }
  return out;
}

}  // namespace glocal_clock
